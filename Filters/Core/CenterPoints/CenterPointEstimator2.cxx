// SPDX-License-Identifier: GPL-3.0-or-later
// Point estimation for curves (thesis chapter 3): strips and rectangles.
#include "CenterPoints/EstimatorDriver.h"
#include "Common/HullTree2.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>

namespace faithful
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace detail
{
template <>
double InitialRadius<2>(double nearestRadius, const CenterPointParameters&)
{
  // initial(s) has radius sqrt(radius(D)), lengths in feature-size units.
  return std::sqrt(nearestRadius);
}

template <>
double RefinedWidth<2>(double initialRadius, double coarseRadius)
{
  // candidate(s, theta) has width min(sqrt(radius(initial)), radius(coarse)/3).
  return std::min(std::sqrt(initialRadius), coarseRadius / 3.0);
}

template <>
struct NeighbourhoodIndex<2> : HullTree2
{
  NeighbourhoodIndex(const PointList<2>& samples, const KdTree<2>&, const CenterPointParameters&)
    : HullTree2(samples)
  {
  }
};

namespace
{
/// Minimum-width strip of the hull of `candidates` (reordered; CGAL, exact predicates:
/// rotating calipers); the hull into `hull`.
Slab<2> StripOfHull(PointList<2>& candidates, std::vector<Kernel::Point_2>& hull)
{
  struct Buffers
  {
    std::vector<Kernel::Point_2> Input;
    PointList<2> Chain;
  };
  Buffers& buffers = ThreadLocal<Buffers>();
  hull.clear();
  if (candidates.size() <= 128)
  {
    ConvexHull2(candidates, buffers.Chain);
    for (const Vec2& p : buffers.Chain)
    {
      hull.emplace_back(p.x(), p.y());
    }
  }
  else
  {
    // Akl–Toussaint first drops the points inside the quadrilateral of the extremes: on
    // the large candidate sets of a disk that falls back to its whole hull, less work than
    // sorting them all (measured: the chain alone +2.7% instructions at noise 0.02).
    std::vector<Kernel::Point_2>& input = buffers.Input;
    input.clear();
    for (const Vec2& p : candidates)
    {
      input.emplace_back(p.x(), p.y());
    }
    CGAL::convex_hull_2(input.begin(), input.end(), std::back_inserter(hull));
  }
  Slab<2> slab;
  if (hull.size() < 2)
  {
    return slab;
  }
  slab.Valid = true;
  if (hull.size() == 2)
  {
    // Collinear samples: a strip of width zero along their line.
    const Vec2 along(hull[1].x() - hull[0].x(), hull[1].y() - hull[0].y());
    slab.Normal = Vec2(-along.y(), along.x()).normalized();
    slab.Width = 0.0;
    return slab;
  }
  std::array<Kernel::Line_2, 2> lines;
  const auto end = CGAL::min_strip_2(hull.begin(), hull.end(), lines.begin());
  if (end - lines.begin() < 2)
  {
    slab.Valid = false;
    return slab;
  }
  const Vec2 normal(lines[0].a(), lines[0].b());
  slab.Normal = normal.normalized();
  slab.Width = std::sqrt(CGAL::squared_distance(lines[1].point(0), lines[0]));
  return slab;
}

} // namespace

template <>
Slab<2> DiskSlab<2>(const NeighbourhoodIndex<2>& index, const Vec2& center, double radius)
{
  // The strip of a point set is the strip of its convex hull: the tree hands over the
  // hulls of the nodes inside the disk and the points of the leaves its boundary cuts.
  // Consecutive calls of a thread are neighbouring disks (Morton order, or the next
  // radius of the same sample) whose strips point almost the same way: first only the
  // points that hold the extent along the directions within a cone around the previous
  // strip's normal are taken, without those other points exceed (the ends of the disk,
  // most of the candidates). Where the strip of these lies in the cone it is the strip
  // of all (a subset is nowhere wider, and along the cone it is as wide): exact, the same
  // hull edge and antipodal vertex; otherwise a wider cone is tried, then the whole hull.
  // Measured (callgrind, 5 000 of 1e6 ellipse samples at noise 0.005, instructions of the
  // whole estimate): 2 024 M with the whole hull always; with the cone 1 713 M at 0.1 rad,
  // 1 583 M at 0.03, 1 500 M at 0.01, 1 578 M at 0.003 (more calls fall back). The wider
  // cone is for the growth steps of a coarse disk that does not meet Rho (its strip turns
  // from one radius to the next): at noise 0.02 (2 000 of 1e6 samples) 1 989 M without it,
  // 1 640 M with 0.05 rad, 1 651 M with 0.1, 1 742 M with 0.3; no change at 0.005.
  constexpr double coneHalfAngle = 0.01;
  constexpr double wideConeHalfAngle = 0.05;
  struct Buffers
  {
    PointList<2> Candidates;
    std::vector<Kernel::Point_2> Hull;
    PointList<2> Seeds; // the previous call's hull
    Vec2 PreviousNormal = Vec2::Zero();
    std::uint64_t PreviousIndex = 0; // the Id of the tree the seeds are points of
  };
  Buffers& buffers = ThreadLocal<Buffers>();
  PointList<2>& candidates = buffers.Candidates;
  std::vector<Kernel::Point_2>& hull = buffers.Hull;
  PointList<2>& seeds = buffers.Seeds;
  Vec2& previousNormal = buffers.PreviousNormal;
  std::uint64_t& previousIndex = buffers.PreviousIndex;
  auto remember = [&](const Slab<2>& slab) {
    seeds.clear();
    for (const auto& p : hull)
    {
      seeds.emplace_back(p.x(), p.y());
    }
    previousIndex = index.Id();
    previousNormal = slab.Valid ? slab.Normal : Vec2::Zero();
    return slab;
  };
  if (previousIndex == index.Id() && previousNormal.squaredNorm() > 0.5)
  {
    for (const double cone : { coneHalfAngle, wideConeHalfAngle })
    {
      index.DiskConeCandidates(center, radius, previousNormal, cone, seeds, candidates);
      const Slab<2> slab = StripOfHull(candidates, hull);
      if (slab.Valid && hull.size() > 2 && std::abs(slab.Normal.dot(previousNormal)) >= std::cos(cone))
      {
        return remember(slab);
      }
    }
  }
  index.DiskHullCandidates(center, radius, candidates);
  return remember(StripOfHull(candidates, hull));
}

template <>
void RefineNeighbourhood<2>(const NeighbourhoodIndex<2>& index, const Vec2& s,
  const CenterPointParameters& parameters, CenterPoint<2>& point)
{
  // candidate(s, theta): the slab through s of width point.Width (RefinedWidth) whose
  // direction makes angle theta with the strip normal N_s; rectangle(s, theta) bounds the
  // samples in candidate ∩ coarse along that direction.
  const double unit = parameters.FeatureSize;
  const double width = point.Width;
  const double half = 0.5 * width * unit;
  const double radius = point.CoarseRadius * unit;
  const Vec2 n = point.Normal;
  const Vec2 t(-n.y(), n.x());
  const double maxTilt = parameters.MaxTilt;
  auto direction = [&](double theta) { return Vec2(std::cos(theta) * n + std::sin(theta) * t); };
  // The samples that can bound any tilted rectangle, once, in the frame (N_s, T_s).
  struct Buffers
  {
    PointList<2> Candidates, Frame, Unsorted;
    std::vector<std::uint32_t> BucketOf, BucketBegin, Fill;
    std::vector<double> BucketLowA, BucketHighA;
  };
  Buffers& w = ThreadLocal<Buffers>();
  PointList<2>& candidates = w.Candidates;
  PointList<2>& frame = w.Frame;
  std::uint32_t loose = 0;
  std::uint32_t inside = 0;
  index.TiltedSlabCandidates(s, radius, n, half, maxTilt, candidates, loose, inside);
  // In buckets of their normal coordinate a (x in the frame), lowest first. A sample in
  // the slab tilted by theta projects on its direction within (a -+ half |sin theta|) /
  // cos theta, so the scans for the highest and the lowest projection stop at the first
  // bucket that cannot improve them: the extent is the full scan's, to the bit.
  PointList<2>& unsorted = w.Unsorted;
  std::vector<std::uint32_t>& bucketOf = w.BucketOf;
  std::vector<std::uint32_t>& bucketBegin = w.BucketBegin;
  std::vector<std::uint32_t>& fill = w.Fill;
  std::vector<double>& bucketLowA = w.BucketLowA;
  std::vector<double>& bucketHighA = w.BucketHighA;
  double aLow = std::numeric_limits<double>::infinity();
  double aHigh = -aLow;
  unsorted.clear();
  for (const Vec2& p : candidates)
  {
    unsorted.emplace_back((p - s).dot(n), (p - s).dot(t));
    aLow = std::min(aLow, unsorted.back().x());
    aHigh = std::max(aHigh, unsorted.back().x());
  }
  const std::size_t buckets = std::clamp<std::size_t>(unsorted.size() / 8, 1, 256);
  const double bucketScale = aHigh > aLow ? buckets / (aHigh - aLow) : 0.0;
  bucketOf.resize(unsorted.size());
  bucketBegin.assign(buckets + 1, 0);
  bucketLowA.assign(buckets, std::numeric_limits<double>::infinity());
  bucketHighA.assign(buckets, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < unsorted.size(); ++i)
  {
    const double a = unsorted[i].x();
    const auto k = std::min<std::size_t>(buckets - 1, static_cast<std::size_t>((a - aLow) * bucketScale));
    bucketOf[i] = static_cast<std::uint32_t>(k);
    ++bucketBegin[k + 1];
    bucketLowA[k] = std::min(bucketLowA[k], a);
    bucketHighA[k] = std::max(bucketHighA[k], a);
  }
  for (std::size_t k = 0; k < buckets; ++k)
  {
    bucketBegin[k + 1] += bucketBegin[k];
  }
  // Counting sort into the buckets.
  frame.resize(unsorted.size());
  fill.assign(bucketBegin.begin(), bucketBegin.end() - 1);
  for (std::size_t i = 0; i < unsorted.size(); ++i)
  {
    frame[fill[bucketOf[i]]++] = unsorted[i];
  }
  // Covers the rounding of the projections against that of the bound.
  const double margin = 1e-12 * (std::abs(aLow) + std::abs(aHigh) + half);
  auto extent = [&](double theta) {
    const double c = std::cos(theta);
    const double sn = std::sin(theta);
    const double spread = half * std::abs(sn);
    HullTree2::Extent e{ std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
    for (std::size_t k = buckets; k-- > 0;)
    {
      if (bucketBegin[k] == bucketBegin[k + 1])
      {
        continue; // an empty bucket bounds nothing below it
      }
      if ((bucketHighA[k] + spread) / c + margin < e.High)
      {
        break;
      }
      for (std::uint32_t i = bucketBegin[k]; i < bucketBegin[k + 1]; ++i)
      {
        const Vec2& q = frame[i];
        if (std::abs(q.y() * c - q.x() * sn) <= half)
        {
          e.High = std::max(e.High, q.x() * c + q.y() * sn);
        }
      }
    }
    for (std::size_t k = 0; k < buckets; ++k)
    {
      if (bucketBegin[k] == bucketBegin[k + 1])
      {
        continue;
      }
      if ((bucketLowA[k] - spread) / c - margin > e.Low)
      {
        break;
      }
      for (std::uint32_t i = bucketBegin[k]; i < bucketBegin[k + 1]; ++i)
      {
        const Vec2& q = frame[i];
        if (std::abs(q.y() * c - q.x() * sn) <= half)
        {
          e.Low = std::min(e.Low, q.x() * c + q.y() * sn);
        }
      }
    }
    return e;
  };
  auto height = [](const HullTree2::Extent& e) { return e.Empty() ? 0.0 : e.High - e.Low; };

  // height(theta) is piecewise smooth with jumps where samples enter or leave the slab:
  // scan a uniform grid of tilts, then narrow the best bracket by golden sections.
  constexpr int gridSteps = 32;
  constexpr int goldenSteps = 24;
  double bestTheta = 0.0;
  HullTree2::Extent best = extent(0.0);
  const double step = 2.0 * maxTilt / gridSteps;
  for (int i = 0; i <= gridSteps && maxTilt > 0.0; ++i)
  {
    const double theta = -maxTilt + i * step;
    const HullTree2::Extent e = extent(theta);
    if (height(e) < height(best))
    {
      best = e;
      bestTheta = theta;
    }
  }
  double lo = std::max(-maxTilt, bestTheta - step);
  double hi = std::min(maxTilt, bestTheta + step);
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - golden * (hi - lo);
  double x2 = lo + golden * (hi - lo);
  HullTree2::Extent e1 = extent(x1);
  HullTree2::Extent e2 = extent(x2);
  for (int i = 0; i < goldenSteps && maxTilt > 0.0; ++i)
  {
    if (height(e1) < height(best))
    {
      best = e1;
      bestTheta = x1;
    }
    if (height(e2) < height(best))
    {
      best = e2;
      bestTheta = x2;
    }
    if (height(e1) <= height(e2))
    {
      hi = x2;
      x2 = x1;
      e2 = e1;
      x1 = hi - golden * (hi - lo);
      e1 = extent(x1);
    }
    else
    {
      lo = x1;
      x1 = x2;
      e1 = e2;
      x2 = lo + golden * (hi - lo);
      e2 = extent(x2);
    }
  }
  const Vec2 axis = direction(bestTheta);
  point.Normal = axis;
  point.Height = height(best) / unit;
  // The samples of the final rectangle: those of the nodes inside every tilted slab, and
  // the loose candidates inside this one (the test of SlabCount, which no longer walks).
  const Vec2 across(-axis.y(), axis.x());
  std::uint32_t count = inside;
  for (std::uint32_t i = 0; i < loose; ++i)
  {
    count += std::abs((candidates[i] - s).dot(across)) <= half ? 1u : 0u;
  }
  point.RefinedCount = count;
  point.Center = best.Empty() ? Vec2::Zero() : Vec2(axis * (0.5 * (best.Low + best.High) / unit));
}
} // namespace detail

template class CenterPointEstimator<2>;
template std::vector<CenterPoint<2>> EstimateCenterPoints<2>(const PointList<2>&,
  const CenterPointParameters&, const ProgressCallback&, double, double);
} // namespace faithful
