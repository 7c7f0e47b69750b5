// SPDX-License-Identifier: GPL-3.0-or-later
// Point estimation for curves (thesis chapter 3): strips and rectangles.
#include "CenterPoints/EstimatorDriver.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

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
Slab<2> MinimumWidthSlab<2>(const PointList<2>& points, PointList<2>& hullOut)
{
  thread_local std::vector<Kernel::Point_2> input;
  thread_local std::vector<Kernel::Point_2> hull;
  input.clear();
  hull.clear();
  for (const Vec2& p : points)
  {
    input.emplace_back(p.x(), p.y());
  }
  CGAL::convex_hull_2(input.begin(), input.end(), std::back_inserter(hull));
  hullOut.clear();
  for (const auto& p : hull)
  {
    hullOut.emplace_back(p.x(), p.y());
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
    const Vec2 along = hullOut[1] - hullOut[0];
    slab.Normal = Vec2(-along.y(), along.x()).normalized();
    slab.Width = 0.0;
    return slab;
  }
  // Rotating calipers over the hull (CGAL): exact minimum-width strip.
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

namespace
{
struct RectangleExtent
{
  double Low = 0.0;
  double High = 0.0;
  std::uint32_t Count = 0;
  double Height() const { return this->High - this->Low; }
};
} // namespace

template <>
void RefineNeighbourhood<2>(
  const PointList<2>& localPoints, const CenterPointParameters& parameters, CenterPoint<2>& point)
{
  // candidate(s, theta): the slab through s of width min(sqrt(radius(initial)),
  // radius(coarse)/3) whose direction makes angle theta with the strip normal N_s;
  // rectangle(s, theta) bounds the samples in candidate ∩ coarse along that direction.
  const double width = std::min(std::sqrt(point.InitialRadius), point.CoarseRadius / 3.0);
  const double half = 0.5 * width;
  const Vec2 n = point.Normal;
  const Vec2 t(-n.y(), n.x());
  const double maxTilt = parameters.MaxTilt;

  // Samples that no candidate of the tilt range can hold are dropped once.
  thread_local std::vector<Vec2> frame; // (along N_s, along T_s)
  frame.clear();
  const double cosMax = std::cos(maxTilt);
  const double sinMax = std::sin(maxTilt);
  for (const Vec2& p : localPoints)
  {
    const double a = p.dot(n);
    const double b = p.dot(t);
    if (std::abs(b) * cosMax - std::abs(a) * sinMax <= half)
    {
      frame.emplace_back(a, b);
    }
  }
  auto extent = [&](double theta) {
    const double c = std::cos(theta);
    const double sn = std::sin(theta);
    RectangleExtent e;
    e.Low = std::numeric_limits<double>::infinity();
    e.High = -std::numeric_limits<double>::infinity();
    for (const Vec2& q : frame)
    {
      const double across = -q.x() * sn + q.y() * c;
      if (std::abs(across) <= half)
      {
        const double along = q.x() * c + q.y() * sn;
        e.Low = std::min(e.Low, along);
        e.High = std::max(e.High, along);
        ++e.Count;
      }
    }
    if (e.Count == 0)
    {
      e.Low = e.High = 0.0;
    }
    return e;
  };

  // height(theta) is piecewise smooth with jumps where samples enter or leave the slab:
  // scan a uniform grid of tilts, then narrow the best bracket by golden sections.
  constexpr int gridSteps = 32;
  constexpr int goldenSteps = 24;
  double bestTheta = 0.0;
  RectangleExtent best = extent(0.0);
  const double step = 2.0 * maxTilt / gridSteps;
  for (int i = 0; i <= gridSteps; ++i)
  {
    const double theta = -maxTilt + i * step;
    const RectangleExtent e = extent(theta);
    if (e.Height() < best.Height())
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
  RectangleExtent e1 = extent(x1);
  RectangleExtent e2 = extent(x2);
  for (int i = 0; i < goldenSteps; ++i)
  {
    if (e1.Height() < best.Height())
    {
      best = e1;
      bestTheta = x1;
    }
    if (e2.Height() < best.Height())
    {
      best = e2;
      bestTheta = x2;
    }
    if (e1.Height() <= e2.Height())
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
  const Vec2 axis = std::cos(bestTheta) * n + std::sin(bestTheta) * t;
  point.Normal = axis;
  point.Width = width;
  point.Height = best.Height();
  point.RefinedCount = best.Count;
  point.Center = axis * (0.5 * (best.Low + best.High));
}
} // namespace detail

template std::vector<CenterPoint<2>> EstimateCenterPoints<2>(const PointList<2>&,
  const CenterPointParameters&, const ProgressCallback&, double, double);
} // namespace faithful
