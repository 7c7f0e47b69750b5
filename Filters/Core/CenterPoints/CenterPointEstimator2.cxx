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
  // The search for the lowest rectangle: a grid of tilts, then golden sections.
  constexpr int gridSteps = 32;
  constexpr int goldenSteps = 24;
  // The samples that can bound any tilted rectangle, once, in the frame (N_s, T_s).
  struct Buffers
  {
    PointList<2> Candidates, Loose, InEvery, Unsorted;
    std::vector<double> A, B; // the frame coordinates, cell by cell
    std::vector<std::uint32_t> CellOf, CellBegin, Fill;
    std::vector<double> RowLowA, RowHighA;
    double GridTilt = std::numeric_limits<double>::quiet_NaN();
    std::array<double, gridSteps + 1> GridCos, GridSin;
  };
  Buffers& w = ThreadLocal<Buffers>();
  PointList<2>& candidates = w.Candidates;
  PointList<2>& loose = w.Loose;
  std::uint32_t inside = 0;
  index.TiltedSlabCandidates(s, radius, n, half, maxTilt, candidates, loose, inside, w.InEvery);
  // In cells of a grid over the frame: rows of the normal coordinate a (x), lowest first,
  // each cut into columns of the tangential coordinate b (y). A sample in the slab tilted
  // by theta projects on its direction within (a -+ half |sin theta|) / cos theta, and
  // at most a_row cos theta + b_column sin theta, so the scans for the highest and the
  // lowest projection stop at the first row that cannot improve them and skip the
  // columns that cannot: the extent is the full scan's, to the bit. On a noisy curve the
  // highest point of a tilted slab is near a corner of the rectangle: of the rows a
  // steep tilt must scan, one column each.
  PointList<2>& unsorted = w.Unsorted;
  std::vector<std::uint32_t>& cellOf = w.CellOf;
  std::vector<std::uint32_t>& cellBegin = w.CellBegin;
  std::vector<std::uint32_t>& fill = w.Fill;
  std::vector<double>& rowLowA = w.RowLowA;
  std::vector<double>& rowHighA = w.RowHighA;
  double aLow = std::numeric_limits<double>::infinity();
  double aHigh = -aLow;
  double bLow = aLow;
  double bHigh = -aLow;
  unsorted.clear();
  for (const Vec2& p : candidates)
  {
    const Vec2 q((p - s).dot(n), (p - s).dot(t));
    unsorted.push_back(q);
    aLow = std::min(aLow, q.x());
    aHigh = std::max(aHigh, q.x());
    bLow = std::min(bLow, q.y());
    bHigh = std::max(bHigh, q.y());
  }
  // The tree's points in every tilted slab (the highest and the lowest found along the
  // cone's edges) count in every extent, so they bound the height of any tilt from below:
  // the grid skips a tilt whose bound exceeds the best height by more than the rounding
  // of projections made in another order (the margin). On the 10^6-sample ellipse the
  // full estimate's refined(s) 9.45 -> 8.08 s (two threads).
  std::array<Vec2, 4> every;
  const bool bounded = w.InEvery.size() == every.size();
  for (std::size_t k = 0; k < w.InEvery.size() && bounded; ++k)
  {
    every[k] = Vec2((w.InEvery[k] - s).dot(n), (w.InEvery[k] - s).dot(t));
  }
  const double boundMargin = 1e-12 * (radius + half);
  auto heightBound = [&](double c, double sn) {
    const double high = std::max(every[0].x() * c + every[0].y() * sn, every[1].x() * c + every[1].y() * sn);
    const double low = std::min(every[2].x() * c + every[2].y() * sn, every[3].x() * c + every[3].y() * sn);
    return high - low;
  };
  constexpr std::size_t columns = 4;
  const std::size_t rows = std::clamp<std::size_t>(unsorted.size() / 8, 1, 256);
  const double rowScale = aHigh > aLow ? rows / (aHigh - aLow) : 0.0;
  const double columnScale = bHigh > bLow ? columns / (bHigh - bLow) : 0.0;
  std::array<double, columns> columnLowB, columnHighB;
  columnLowB.fill(std::numeric_limits<double>::infinity());
  columnHighB.fill(-std::numeric_limits<double>::infinity());
  cellOf.resize(unsorted.size());
  cellBegin.assign(rows * columns + 1, 0);
  rowLowA.assign(rows, std::numeric_limits<double>::infinity());
  rowHighA.assign(rows, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < unsorted.size(); ++i)
  {
    const double a = unsorted[i].x();
    const double b = unsorted[i].y();
    const auto row = std::min<std::size_t>(rows - 1, static_cast<std::size_t>((a - aLow) * rowScale));
    const auto column = std::min<std::size_t>(columns - 1, static_cast<std::size_t>((b - bLow) * columnScale));
    const std::size_t cell = row * columns + column;
    cellOf[i] = static_cast<std::uint32_t>(cell);
    ++cellBegin[cell + 1];
    rowLowA[row] = std::min(rowLowA[row], a);
    rowHighA[row] = std::max(rowHighA[row], a);
    columnLowB[column] = std::min(columnLowB[column], b);
    columnHighB[column] = std::max(columnHighB[column], b);
  }
  for (std::size_t k = 0; k < rows * columns; ++k)
  {
    cellBegin[k + 1] += cellBegin[k];
  }
  // Counting sort into the cells.
  std::vector<double>& frameA = w.A;
  std::vector<double>& frameB = w.B;
  frameA.resize(unsorted.size());
  frameB.resize(unsorted.size());
  fill.assign(cellBegin.begin(), cellBegin.end() - 1);
  for (std::size_t i = 0; i < unsorted.size(); ++i)
  {
    const std::uint32_t to = fill[cellOf[i]]++;
    frameA[to] = unsorted[i].x();
    frameB[to] = unsorted[i].y();
  }
  // Covers the rounding of the projections against that of the bounds.
  const double margin = 1e-12 * (std::abs(aLow) + std::abs(aHigh) + std::abs(bLow) + std::abs(bHigh) + half);
  const double none = -std::numeric_limits<double>::infinity();
  // Highest a c + b sn in the slab over a row whose a c are at most aBound c (the lowest
  // projection is minus the highest along (-c, -sn), whose slab is the same).
  auto highestInRow = [&](std::size_t row, double aBound, double c, double sn, double high) {
    const double reach = aBound * c + margin;
    auto scan = [&](std::size_t column) {
      const std::size_t cell = row * columns + column;
      for (std::uint32_t i = cellBegin[cell]; i < cellBegin[cell + 1]; ++i)
      {
        const double along = frameA[i] * c + frameB[i] * sn;
        // Which points of a cell lie in a tilted slab is unpredictable: no branch.
        high = std::max(high, std::abs(frameB[i] * c - frameA[i] * sn) <= half ? along : none);
      }
    };
    // Columns in decreasing order of their bound; one no point falls in bounds nothing.
    if (sn >= 0.0)
    {
      for (std::size_t column = columns; column-- > 0;)
      {
        if (columnLowB[column] <= columnHighB[column])
        {
          if (reach + columnHighB[column] * sn < high)
          {
            break;
          }
          scan(column);
        }
      }
    }
    else
    {
      for (std::size_t column = 0; column < columns; ++column)
      {
        if (columnLowB[column] <= columnHighB[column])
        {
          if (reach + columnLowB[column] * sn < high)
          {
            break;
          }
          scan(column);
        }
      }
    }
    return high;
  };
  auto extentAt = [&](double c, double sn) {
    const double spread = half * std::abs(sn);
    const double inverseC = 1.0 / c; // the margin covers its rounding
    double high = none;
    double lowNegated = none;
    for (std::size_t row = rows; row-- > 0;)
    {
      if (cellBegin[row * columns] == cellBegin[(row + 1) * columns])
      {
        continue; // an empty row bounds nothing below it
      }
      if ((rowHighA[row] + spread) * inverseC + margin < high)
      {
        break;
      }
      high = highestInRow(row, rowHighA[row], c, sn, high);
    }
    for (std::size_t row = 0; row < rows; ++row)
    {
      if (cellBegin[row * columns] == cellBegin[(row + 1) * columns])
      {
        continue;
      }
      if ((rowLowA[row] - spread) * inverseC - margin > -lowNegated)
      {
        break;
      }
      lowNegated = highestInRow(row, rowLowA[row], -c, -sn, lowNegated);
    }
    return HullTree2::Extent{ -lowNegated, high };
  };
  auto extent = [&](double theta) { return extentAt(std::cos(theta), std::sin(theta)); };
  auto height = [](const HullTree2::Extent& e) { return e.Empty() ? 0.0 : e.High - e.Low; };

  // height(theta) is piecewise smooth with jumps where samples enter or leave the slab:
  // scan a uniform grid of tilts, then narrow the best bracket by golden sections.
  double bestTheta = 0.0;
  HullTree2::Extent best = extentAt(1.0, 0.0);
  const double step = 2.0 * maxTilt / gridSteps;
  // The grid's cosines and sines, the same for every sample.
  if (!(w.GridTilt == maxTilt))
  {
    for (int i = 0; i <= gridSteps; ++i)
    {
      const double theta = -maxTilt + i * step;
      w.GridCos[i] = std::cos(theta);
      w.GridSin[i] = std::sin(theta);
    }
    w.GridTilt = maxTilt;
  }
  for (int i = 0; i <= gridSteps && maxTilt > 0.0; ++i)
  {
    const double theta = -maxTilt + i * step;
    if (theta == 0.0)
    {
      continue; // the untilted rectangle: best already
    }
    if (bounded && heightBound(w.GridCos[i], w.GridSin[i]) > height(best) + boundMargin)
    {
      continue; // cannot be lower than best
    }
    const HullTree2::Extent e = extentAt(w.GridCos[i], w.GridSin[i]);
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
  // the loose points inside this one (the test of SlabCount, which no longer walks).
  const Vec2 across(-axis.y(), axis.x());
  std::uint32_t count = inside;
  for (const Vec2& p : loose)
  {
    count += std::abs((p - s).dot(across)) <= half ? 1u : 0u;
  }
  point.RefinedCount = count;
  point.Center = best.Empty() ? Vec2::Zero() : Vec2(axis * (0.5 * (best.Low + best.High) / unit));
}
} // namespace detail

template class CenterPointEstimator<2>;
template std::vector<CenterPoint<2>> EstimateCenterPoints<2>(const PointList<2>&,
  const CenterPointParameters&, const ProgressCallback&, double, double);
} // namespace faithful
