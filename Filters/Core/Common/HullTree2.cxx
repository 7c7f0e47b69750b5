// SPDX-License-Identifier: GPL-3.0-or-later
#include "Common/HullTree2.h"
#include "Common/ThreadLocal.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>

namespace faithful
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Squared distance from c to the box (0 inside).
/// Squared distance from c to the farthest box corner.
inline double BoxFarthest2(const Vec2& c, const Vec2& low, const Vec2& high)
{
  const double dx = std::max(std::abs(c.x() - low.x()), std::abs(high.x() - c.x()));
  const double dy = std::max(std::abs(c.y() - low.y()), std::abs(high.y() - c.y()));
  return dx * dx + dy * dy;
}

/// Range of <p - c, a> over the box: its centre's value plus or minus the half-extents
/// weighted by |a|.
inline void BoxRange(const Vec2& c, const Vec2& a, const Vec2& low, const Vec2& high, double& lo, double& hi)
{
  const double middle = (0.5 * (low + high) - c).dot(a);
  const double spread = 0.5 * ((high - low).cwiseProduct(a.cwiseAbs())).sum();
  lo = middle - spread;
  hi = middle + spread;
}
} // namespace

void ConvexHull2(PointList<2>& points, PointList<2>& hull)
{
  hull.clear();
  std::sort(points.begin(), points.end(),
    [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3)
  {
    hull.assign(points.begin(), points.end());
    return;
  }
  const auto orientation = Kernel().orientation_2_object();
  auto turnsLeft = [&](const Vec2& p) {
    const Vec2& a = hull[hull.size() - 2];
    const Vec2& b = hull.back();
    return orientation(Kernel::Point_2(a.x(), a.y()), Kernel::Point_2(b.x(), b.y()), Kernel::Point_2(p.x(), p.y()))
      == CGAL::LEFT_TURN;
  };
  for (const Vec2& p : points) // the lower chain, left to right
  {
    while (hull.size() >= 2 && !turnsLeft(p))
    {
      hull.pop_back();
    }
    hull.push_back(p);
  }
  const std::size_t lower = hull.size();
  for (auto p = points.rbegin() + 1; p != points.rend(); ++p) // the upper chain, back
  {
    while (hull.size() > lower && !turnsLeft(*p))
    {
      hull.pop_back();
    }
    hull.push_back(*p);
  }
  hull.pop_back(); // the first point, reached again
}

HullTree2::HullTree2(const PointList<2>& points, std::uint32_t leafSize)
  : InstanceId(UniqueId())
  , LeafSize(std::max<std::uint32_t>(2, leafSize))
  // The build partitions a copy of the points itself, so that a node's points are
  // contiguous (partitioning ids into the input cost a cache miss per point read: at 1e6
  // samples in random order the build took 0.8 s, mostly there). The same comparisons on
  // the same keys in the same order as over ids: the same tree.
  , Sorted(points)
{
  this->Nodes.reserve(2 * points.size() / this->LeafSize + 2);
  if (!points.empty())
  {
    this->Build(0, static_cast<std::uint32_t>(points.size()));
  }
  this->HullInput = {};
  this->HullOutput = {};
}

std::int32_t HullTree2::Build(std::uint32_t begin, std::uint32_t end)
{
  const std::int32_t index = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.emplace_back();
  Vec2 low = this->Sorted[begin];
  Vec2 high = low;
  for (std::uint32_t i = begin; i < end; ++i)
  {
    low = low.cwiseMin(this->Sorted[i]);
    high = high.cwiseMax(this->Sorted[i]);
  }
  std::int32_t left = -1, right = -1;
  PointList<2>& input = this->HullInput;
  input.clear();
  if (end - begin > this->LeafSize)
  {
    const std::uint32_t middle = SplitAtMedian<2>(
      this->Sorted, begin, end, low, high, [](const Vec2& p) -> const Vec2& { return p; });
    left = this->Build(begin, middle);
    right = this->Build(middle, end);
    // The hull of a node is the hull of its children's hulls (input is filled only now:
    // the children's builds use it too).
    input.clear();
    for (const std::int32_t child : { left, right })
    {
      input.insert(input.end(), this->Hulls.begin() + this->Nodes[child].HullBegin,
        this->Hulls.begin() + this->Nodes[child].HullEnd);
    }
  }
  else
  {
    for (std::uint32_t i = begin; i < end; ++i)
    {
      input.push_back(this->Sorted[i]);
    }
  }
  ConvexHull2(input, this->HullOutput);
  Node& node = this->Nodes[index];
  node.Low = low;
  node.High = high;
  node.Begin = begin;
  node.End = end;
  node.Left = left;
  node.Right = right;
  node.HullBegin = static_cast<std::uint32_t>(this->Hulls.size());
  this->Hulls.insert(this->Hulls.end(), this->HullOutput.begin(), this->HullOutput.end());
  node.HullEnd = static_cast<std::uint32_t>(this->Hulls.size());
  return index;
}

/// Depth-first walk over the nodes that meet disk(c, r) ∩ R for a convex region R:
/// classify(node) tells whether the node's box is outside R, inside it, or crosses it.
template <class Classify, class Inside, class Leaf>
void HullTree2::VisitNodes(const Vec2& c, double r, Classify&& classify, Inside&& inside, Leaf&& leaf) const
{
  if (this->Nodes.empty())
  {
    return;
  }
  const double r2 = r * r * (1.0 + 1e-12); // closed disk, robust to the rounding of r
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (SquaredDistanceToBox<2>(c, node.Low, node.High) > r2)
    {
      continue;
    }
    const Region region = classify(node);
    if (region == Region::Outside)
    {
      continue;
    }
    if (region == Region::Inside && BoxFarthest2(c, node.Low, node.High) <= r2)
    {
      inside(node);
    }
    else if (node.Left < 0)
    {
      leaf(node);
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
}

/// contains(q) tells whether q - c (a point, relative to c) is in R; point(p) receives the
/// points of the leaves the boundary of disk ∩ R crosses that lie in it.
template <class Classify, class Contains, class Inside, class Point>
void HullTree2::Walk(const Vec2& c, double r, Classify&& classify, Contains&& contains,
  Inside&& inside, Point&& point) const
{
  const double r2 = r * r * (1.0 + 1e-12);
  this->VisitNodes(c, r, classify, inside, [&](const Node& node) {
    for (std::uint32_t i = node.Begin; i < node.End; ++i)
    {
      const Vec2& p = this->Sorted[i];
      const Vec2 q = p - c;
      if (q.squaredNorm() <= r2 && contains(q))
      {
        point(p);
      }
    }
  });
}

void HullTree2::DiskHullCandidates(const Vec2& c, double r, PointList<2>& out) const
{
  out.clear();
  this->Walk(
    c, r, [](const Node&) { return Region::Inside; }, [](const Vec2&) { return true; },
    [&](const Node& node) {
      out.insert(out.end(), this->Hulls.begin() + node.HullBegin, this->Hulls.begin() + node.HullEnd);
    },
    [&](const Vec2& p) { out.push_back(p); });
}

void HullTree2::DiskConeCandidates(
  const Vec2& c, double r, const Vec2& n, double halfAngle, const PointList<2>& seeds, PointList<2>& out) const
{
  out.clear();
  const Vec2 t(-n.y(), n.x());
  const Vec2 u1 = std::cos(halfAngle) * n - std::sin(halfAngle) * t;
  const Vec2 u2 = std::cos(halfAngle) * n + std::sin(halfAngle) * t;
  // Per side the point highest along u1 and the one highest along u2, with both of their
  // projections (the lower side's negated, along -u1 and -u2).
  struct Highest
  {
    double Along1 = -std::numeric_limits<double>::infinity();
    double Along2 = -std::numeric_limits<double>::infinity();
  };
  Highest upper1, upper2, lower1, lower2;
  // A skipped point or box must be exceeded by more than the rounding of the projections.
  const double margin = 1e-12 * r;
  auto exceeded = [&](double along1, double along2, const Highest& a, const Highest& b) {
    return (a.Along1 > along1 + margin && a.Along2 > along2 + margin) ||
      (b.Along1 > along1 + margin && b.Along2 > along2 + margin);
  };
  auto offer = [&](const Vec2& p) {
    const Vec2 q = p - c;
    const double v1 = q.dot(u1);
    const double v2 = q.dot(u2);
    if (exceeded(v1, v2, upper1, upper2) && exceeded(-v1, -v2, lower1, lower2))
    {
      return;
    }
    out.push_back(p);
    if (v1 > upper1.Along1)
    {
      upper1 = { v1, v2 };
    }
    if (v2 > upper2.Along2)
    {
      upper2 = { v1, v2 };
    }
    if (-v1 > lower1.Along1)
    {
      lower1 = { -v1, -v2 };
    }
    if (-v2 > lower2.Along2)
    {
      lower2 = { -v1, -v2 };
    }
  };
  const double r2 = r * r * (1.0 + 1e-12);
  for (const Vec2& p : seeds)
  {
    if ((p - c).squaredNorm() <= r2)
    {
      offer(p);
    }
  }
  this->Walk(
    c, r,
    [&](const Node& node) {
      double low1, high1, low2, high2;
      BoxRange(c, u1, node.Low, node.High, low1, high1);
      BoxRange(c, u2, node.Low, node.High, low2, high2);
      return exceeded(high1, high2, upper1, upper2) && exceeded(-low1, -low2, lower1, lower2) ? Region::Outside
                                                                                               : Region::Inside;
    },
    [](const Vec2&) { return true; },
    [&](const Node& node) {
      for (std::uint32_t h = node.HullBegin; h < node.HullEnd; ++h)
      {
        offer(this->Hulls[h]);
      }
    },
    offer);
  // A point taken before a higher one was found is dropped now in the same way: fewer
  // points to hull (7 098 samples of the 1e6 at noise 0.005: the coarse stage 359 M ->
  // 346 M instructions, mispredicted branches 2.19 M -> 1.96 M). The points that hold the
  // extent along a direction of the cone are never exceeded along both of its edges, so
  // they stay: the strip is the same.
  std::size_t kept = 0;
  for (const Vec2& p : out)
  {
    const Vec2 q = p - c;
    const double v1 = q.dot(u1);
    const double v2 = q.dot(u2);
    if (!(exceeded(v1, v2, upper1, upper2) && exceeded(-v1, -v2, lower1, lower2)))
    {
      out[kept++] = p;
    }
  }
  out.resize(kept);
}

void HullTree2::TiltedSlabCandidates(const Vec2& c, double r, const Vec2& n, double half, double maxTilt,
  PointList<2>& out, std::uint32_t& loose, std::uint32_t& inside) const
{
  out.clear();
  inside = 0;
  // The hull vertices of the inside nodes, appended after the loose points.
  struct Buffers
  {
    PointList<2> Hulls;
  };
  PointList<2>& hulls = ThreadLocal<Buffers>().Hulls;
  hulls.clear();
  // With a = <q - c, n>, b = <q - c, t0>: q is in the slab tilted by theta iff
  // |b cos(theta) - a sin(theta)| <= half, so it is in some slab only if
  // |b| cos(maxTilt) - |a| sin(maxTilt) <= half, and in all of them if
  // |a| sin(maxTilt) + |b| <= half.
  const Vec2 t0(-n.y(), n.x());
  const double cosMax = std::cos(maxTilt);
  const double sinMax = std::sin(maxTilt);
  this->Walk(
    c, r,
    [&](const Node& node) {
      double aLow, aHigh, bLow, bHigh;
      BoxRange(c, n, node.Low, node.High, aLow, aHigh);
      BoxRange(c, t0, node.Low, node.High, bLow, bHigh);
      const double maxA = std::max(std::abs(aLow), std::abs(aHigh));
      const double maxB = std::max(std::abs(bLow), std::abs(bHigh));
      const double minB =
        (bLow <= 0.0 && bHigh >= 0.0) ? 0.0 : std::min(std::abs(bLow), std::abs(bHigh));
      if (minB * cosMax - maxA * sinMax > half)
      {
        return Region::Outside;
      }
      return maxA * sinMax + maxB <= half ? Region::Inside : Region::Crosses;
    },
    [&](const Vec2& q) { return std::abs(q.dot(t0)) * cosMax - std::abs(q.dot(n)) * sinMax <= half; },
    [&](const Node& node) {
      // Every point of the node is in every tilted slab: its extremes are hull vertices.
      hulls.insert(hulls.end(), this->Hulls.begin() + node.HullBegin, this->Hulls.begin() + node.HullEnd);
      inside += node.End - node.Begin;
    },
    [&](const Vec2& p) { out.push_back(p); });
  loose = static_cast<std::uint32_t>(out.size());
  out.insert(out.end(), hulls.begin(), hulls.end());
}

void HullTree2::PointsWithin(const Vec2& c, double r, PointList<2>& out) const
{
  out.clear();
  this->Walk(
    c, r, [](const Node&) { return Region::Inside; }, [](const Vec2&) { return true; },
    [&](const Node& node) { out.insert(out.end(), this->Sorted.begin() + node.Begin, this->Sorted.begin() + node.End); },
    [&](const Vec2& p) { out.push_back(p); });
}

std::uint32_t HullTree2::SlabCount(const Vec2& c, double r, const Vec2& d, double half) const
{
  const Vec2 t(-d.y(), d.x());
  std::uint32_t count = 0;
  this->Walk(
    c, r,
    [&](const Node& node) {
      double low, high;
      BoxRange(c, t, node.Low, node.High, low, high);
      if (low > half || high < -half)
      {
        return Region::Outside;
      }
      return (low >= -half && high <= half) ? Region::Inside : Region::Crosses;
    },
    [&](const Vec2& q) { return std::abs(q.dot(t)) <= half; },
    [&](const Node& node) { count += node.End - node.Begin; }, [&](const Vec2&) { ++count; });
  return count;
}
} // namespace faithful
