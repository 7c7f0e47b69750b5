// SPDX-License-Identifier: GPL-3.0-or-later
#include "LipschitzMesher/LipschitzRadius.h"

#include "Common/KdTree.h"
#include "Common/Parallel.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

namespace faithful
{
namespace
{
constexpr double Degree = 3.14159265358979323846 / 180.0;
}

double ChewTheoremMaximumAngle()
{
  return std::atan(std::sqrt(3.0) / 5.0);
}

double ChewTheoremEpsilonFactor(double theta)
{
  const double c2 = std::cos(theta) * std::cos(theta);
  return c2 / (7.0 * std::sqrt(1.0 + c2 * c2));
}

double ChewTheoremHausdorffFactor(double theta)
{
  const double c2 = std::cos(theta) * std::cos(theta);
  return std::sqrt(1.0 + 1.0 / (c2 * c2));
}

double MinimumLipschitzConstant(double deviation)
{
  const double s = std::sin(0.5 * deviation);
  const double denominator = 3.0 - 4.0 * s * s;
  return denominator > 0.0 ? 2.0 * s / std::sqrt(denominator)
                           : std::numeric_limits<double>::infinity();
}

namespace
{
/// The sample split by normal direction (a cube map of 6 x 4 x 4 cells), each part with its
/// k-d tree and the cone that holds its normals. A query for "the nearest sample whose
/// normal deviates by more than θ" then skips every part whose cone lies within θ of the
/// query normal: for large θ (facing sheets) only the few parts around -n are searched,
/// instead of every sample within the current radius. For small θ nearly every part
/// deviates, and one search in the whole sample is cheaper (the radius is small then).
class NormalBuckets
{
public:
  explicit NormalBuckets(const SurfaceSample& sample)
    : Sample(sample)
  {
    std::vector<std::vector<std::uint32_t>> members(NumberOfDirectionCells);
    for (std::uint32_t i = 0; i < sample.Points.size(); ++i)
    {
      if (sample.Normals[i].squaredNorm() > 0.0)
      {
        members[DirectionCell(sample.Normals[i])].push_back(i);
      }
    }
    this->Parts.reserve(members.size());
    for (auto& ids : members)
    {
      if (ids.empty())
      {
        continue;
      }
      Part& part = this->Parts.emplace_back();
      part.Ids = std::move(ids);
      Vec3 sum = Vec3::Zero();
      for (std::uint32_t i : part.Ids)
      {
        part.Points.push_back(sample.Points[i]);
        part.Normals.push_back(sample.Normals[i]);
        sum += sample.Normals[i];
      }
      part.Axis = sum.norm() > 0.0 ? Vec3(sum.normalized()) : sample.Normals[part.Ids.front()];
      for (std::uint32_t i : part.Ids)
      {
        part.Spread = std::max(part.Spread, std::acos(std::clamp(part.Axis.dot(sample.Normals[i]), -1.0, 1.0)));
      }
    }
  }

  /// The k-d trees that queries with this θ use, built once on first need.
  void Prepare(double theta)
  {
    if (theta < RightAngle)
    {
      if (!this->All)
      {
        this->All = std::make_unique<KdTree<3>>(this->Sample.Points);
      }
      return;
    }
    for (Part& part : this->Parts)
    {
      if (!part.Tree)
      {
        part.Tree = std::make_unique<KdTree<3>>(part.Points);
      }
    }
  }

  /// Lowers best to the distance from sample i to the nearest sample whose normal deviates
  /// from its own by more than theta, if that is nearer.
  /// cos(θ - spread) per part: a part whose axis is nearer than that to the query normal
  /// has every normal within θ (no acos per query).
  std::vector<double> SkipThresholds(double theta) const
  {
    std::vector<double> thresholds;
    for (const Part& part : this->Parts)
    {
      thresholds.push_back(theta >= part.Spread ? std::cos(theta - part.Spread) : 2.0);
    }
    return thresholds;
  }

  void Query(std::uint32_t i, double theta, double cosTheta, const std::vector<double>& skip,
    double& best) const
  {
    const Vec3& p = this->Sample.Points[i];
    const Vec3& normal = this->Sample.Normals[i];
    if (normal.squaredNorm() == 0.0)
    {
      return;
    }
    if (theta < RightAngle)
    {
      NearestDeviating results{ this->Sample.Normals, normal, cosTheta, best * best };
      this->All->Search(p, results);
      best = std::sqrt(results.Squared);
      return;
    }
    for (std::size_t k = 0; k < this->Parts.size(); ++k)
    {
      const Part& part = this->Parts[k];
      if (normal.dot(part.Axis) >= skip[k])
      {
        continue; // every normal of this part is within theta
      }
      NearestDeviating results{ part.Normals, normal, cosTheta, best * best };
      part.Tree->Search(p, results);
      best = std::sqrt(results.Squared);
    }
  }

private:
  /// A shrinking search for the nearest sample whose normal deviates by more than θ.
  struct NearestDeviating
  {
    const PointList<3>& Normals;
    const Vec3& Normal;
    double CosTheta;
    double Squared;
    void init() {}
    bool full() const { return true; }
    double worstDist() const { return this->Squared; }
    bool addPoint(double squaredDistance, std::uint32_t id)
    {
      const Vec3& other = this->Normals[id];
      if (squaredDistance < this->Squared && this->Normal.dot(other) < this->CosTheta && other.squaredNorm() > 0.0)
      {
        this->Squared = squaredDistance;
      }
      return true;
    }
  };

  struct Part
  {
    std::vector<std::uint32_t> Ids;
    PointList<3> Points;
    PointList<3> Normals;
    Vec3 Axis = Vec3::UnitZ();
    double Spread = 0.0;
    std::unique_ptr<KdTree<3>> Tree;
  };
  static constexpr double RightAngle = 0.5 * 3.14159265358979323846;
  const SurfaceSample& Sample;
  std::unique_ptr<KdTree<3>> All;
  std::vector<Part> Parts;
};

double LipschitzRadius(NormalBuckets& buckets, const SurfaceSample& sample, double theta, double spacing)
{
  buckets.Prepare(theta);
  const std::size_t n = sample.Points.size();
  if (n < 2)
  {
    return 0.0;
  }
  Box3 box;
  for (const Vec3& p : sample.Points)
  {
    box.Add(p);
  }
  const double cosTheta = std::cos(theta);
  // A random order makes the running minimum fall fast, so later searches are small.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(12345));
  double best = box.Diagonal();
  const std::vector<double> skip = buckets.SkipThresholds(theta);
  // From growing subsets of the points: r(p) changes by at most |p - q| from q to p (lr is
  // 1-Lipschitz, Lemma 3.2), so a subset's minimum less its covering radius bounds the
  // minimum from below. Once that minimum is large against the covering radius it is good
  // enough (covering <= best / Accuracy: the estimate at most 1/Accuracy below the whole
  // sample's), which spares most of the searches on big, smooth parts. The next subset is
  // the size at which the current minimum would be large enough (covering(m) =
  // spacing sqrt(n / m)), with 20% to spare, at least twice the last one.
  constexpr double Accuracy = 10.0;
  std::size_t done = 0;
  for (std::size_t subset = std::min<std::size_t>(n, 2000);;)
  {
    // Both cores: the minimum over a subset does not depend on the order of its queries
    // (a shared radius that only shrinks merely prunes the searches).
    std::atomic<double> shared{ best };
    ParallelFor(subset - done, [&](std::size_t k) {
      double local = shared.load(std::memory_order_relaxed);
      buckets.Query(order[done + k], theta, cosTheta, skip, local);
      double current = shared.load(std::memory_order_relaxed);
      while (local < current && !shared.compare_exchange_weak(current, local))
      {
      }
    }, {}, 0.0, 1.0);
    best = shared.load();
    done = subset;
    const double covering = spacing * std::sqrt(static_cast<double>(n) / static_cast<double>(subset));
    if (subset == n)
    {
      break;
    }
    if (best >= Accuracy * covering)
    {
      return best - covering;
    }
    const double needed = 1.2 * static_cast<double>(n) * std::pow(Accuracy * spacing / std::max(best, 1e-300), 2.0);
    subset = static_cast<std::size_t>(std::min(static_cast<double>(n), std::max(2.0 * subset, needed)));
  }
  return best;
}
} // namespace

double EstimateLipschitzRadius(const SurfaceSample& sample, double theta, double spacing)
{
  NormalBuckets buckets(sample);
  return LipschitzRadius(buckets, sample, theta, spacing);
}

LipschitzCertificate ChooseChewEpsilon(const SurfaceSample& sample, double sampleSpacing,
  double normalDeviation, double userEpsilon)
{
  LipschitzCertificate certificate;
  certificate.NormalDeviation = normalDeviation;
  certificate.SampleSpacing = sampleSpacing;
  const double thetaMax = ChewTheoremMaximumAngle();
  double thetaMin = 0.0;
  if (normalDeviation >= 0.0)
  {
    thetaMin = std::atan(MinimumLipschitzConstant(normalDeviation));
  }
  std::vector<double> candidates;
  // lr_k grows with θ while the theorem's factor falls by only 6% from 0° to 19.1°, so the
  // largest admissible θ gives the largest ε (up to those 6%, when lr is set by facing
  // sheets rather than curvature); smaller θ are not worth their searches.
  if (19.0 * Degree > thetaMin)
  {
    candidates.push_back(19.0 * Degree);
  }
  if (thetaMin > 0.0 && thetaMin < thetaMax)
  {
    candidates.push_back(std::min(thetaMin * 1.0001, 0.5 * (thetaMin + thetaMax)));
  }
  std::ostringstream explanation;
  NormalBuckets buckets(sample);
  for (double theta : candidates)
  {
    const double radius = LipschitzRadius(buckets, sample, theta, sampleSpacing);
    if (radius < 3.0 * sampleSpacing)
    {
      continue; // a crease or a feature below the sample's resolution
    }
    const double bound = ChewTheoremEpsilonFactor(theta) * radius;
    if (bound > certificate.TheoremEpsilonBound)
    {
      certificate.TheoremEpsilonBound = bound;
      certificate.Theta = theta;
      certificate.LipschitzRadius = radius;
    }
  }
  if (certificate.TheoremEpsilonBound > 0.0)
  {
    // Theorem 7.1 asks for ε strictly below the bound.
    certificate.Epsilon = 0.99 * certificate.TheoremEpsilonBound;
    certificate.EpsilonFromTheorem = true;
    explanation << "Theorem 7.1: theta = " << certificate.Theta / Degree
                << " deg, lr_k = " << certificate.LipschitzRadius << ", epsilon = 0.99 x "
                << certificate.TheoremEpsilonBound;
  }
  else
  {
    const double practicalTheta = 150.0 * Degree;
    certificate.Theta = practicalTheta;
    certificate.LipschitzRadius = LipschitzRadius(buckets, sample, practicalTheta, sampleSpacing);
    certificate.Epsilon = ChewTheoremEpsilonFactor(thetaMax) *
      std::max(certificate.LipschitzRadius, 3.0 * sampleSpacing);
    explanation << "Theorem 7.1 does not apply: no theta below "
                << thetaMax / Degree << " deg has a Lipschitz radius above the sample resolution";
    if (normalDeviation >= 0.0)
    {
      explanation << " (normal deviation " << normalDeviation / Degree << " deg needs theta >= "
                  << thetaMin / Degree << " deg)";
    }
    explanation << "; practical epsilon = " << ChewTheoremEpsilonFactor(thetaMax)
                << " x lr at theta = 150 deg (" << certificate.LipschitzRadius << ")";
  }
  certificate.K = std::tan(std::min(certificate.Theta, 89.0 * Degree));
  if (userEpsilon > 0.0)
  {
    certificate.Epsilon = userEpsilon;
    certificate.EpsilonFromTheorem = false;
    explanation << "; epsilon given by the user: " << userEpsilon;
  }
  certificate.PreconditionsHold = certificate.TheoremEpsilonBound > 0.0 &&
    certificate.Theta < thetaMax && certificate.Epsilon < certificate.TheoremEpsilonBound;
  certificate.HausdorffBound = certificate.Epsilon * ChewTheoremHausdorffFactor(std::min(certificate.Theta, thetaMax));
  explanation << " (lengths relative to the bounding-box diagonal)";
  certificate.Explanation = explanation.str();
  return certificate;
}
} // namespace faithful
