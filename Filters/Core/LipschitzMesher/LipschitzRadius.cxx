// SPDX-License-Identifier: GPL-3.0-or-later
#include "LipschitzMesher/LipschitzRadius.h"

#include "Common/KdTree.h"

#include <algorithm>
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

double EstimateLipschitzRadius(const SurfaceSample& sample, double theta, double spacing)
{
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
  const KdTree<3> tree(sample.Points);
  const double cosTheta = std::cos(theta);
  // A random order makes the running minimum fall fast, so later searches are small.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(12345));
  double best = box.Diagonal();
  std::vector<std::uint32_t> ids;
  auto query = [&](std::uint32_t i) {
    const Vec3& normal = sample.Normals[i];
    if (normal.squaredNorm() == 0.0)
    {
      return;
    }
    tree.WithinRadius(sample.Points[i], best, ids);
    for (std::uint32_t j : ids)
    {
      const Vec3& other = sample.Normals[j];
      if (other.squaredNorm() > 0.0 && normal.dot(other) < cosTheta)
      {
        best = std::min(best, (sample.Points[i] - sample.Points[j]).norm());
      }
    }
  };
  // From growing subsets of the points: r(p) changes by at most |p - q| from q to p (lr is
  // 1-Lipschitz, Lemma 3.2), so a subset's minimum less its covering radius bounds the
  // minimum from below. Once that minimum is large against the covering radius it is good
  // enough, which spares most of the (large) searches on big, smooth parts.
  std::size_t done = 0;
  for (std::size_t subset = std::min<std::size_t>(n, 2000);; subset = std::min(n, 4 * subset))
  {
    for (; done < subset; ++done)
    {
      query(order[done]);
    }
    const double covering = spacing * std::sqrt(static_cast<double>(n) / static_cast<double>(subset));
    if (subset == n)
    {
      break;
    }
    if (best >= 5.0 * covering)
    {
      return best - covering;
    }
  }
  return best;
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
  for (double degrees : { 5.0, 10.0, 15.0, 19.0 })
  {
    if (degrees * Degree > thetaMin)
    {
      candidates.push_back(degrees * Degree);
    }
  }
  if (thetaMin > 0.0 && thetaMin < thetaMax)
  {
    candidates.push_back(std::min(thetaMin * 1.0001, 0.5 * (thetaMin + thetaMax)));
  }
  std::ostringstream explanation;
  for (double theta : candidates)
  {
    const double radius = EstimateLipschitzRadius(sample, theta, sampleSpacing);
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
    certificate.LipschitzRadius = EstimateLipschitzRadius(sample, practicalTheta, sampleSpacing);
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
