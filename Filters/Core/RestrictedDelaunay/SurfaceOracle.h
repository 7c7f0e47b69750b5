// SPDX-License-Identifier: GPL-3.0-or-later
// What the restricted-Delaunay refinement engine asks of a surface S: where a segment (a dual
// Voronoi or power-diagram edge) crosses S, which way S faces, and a dense sample of S to start
// from. Implementations: ImplicitSurfaceOracle (zero set of a function) and TriangleMeshOracle.
// VTK-free and CGAL-free on purpose: the filters and the cores both include it.
#pragma once

#include "Common/Geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace faithful
{
/// Axis-aligned box; also the region the engine restricts the surface to.
struct Box3
{
  Vec3 Low = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 High = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool IsEmpty() const { return !(this->Low.array() <= this->High.array()).all(); }
  double Diagonal() const { return this->IsEmpty() ? 0.0 : (this->High - this->Low).norm(); }
  void Add(const Vec3& p)
  {
    this->Low = this->Low.cwiseMin(p);
    this->High = this->High.cwiseMax(p);
  }
  bool Contains(const Vec3& p) const
  {
    return (p.array() >= this->Low.array()).all() && (p.array() <= this->High.array()).all();
  }
  /// Clips the segment [a, b] to the box (Liang–Barsky); false if nothing is left.
  bool Clip(Vec3& a, Vec3& b) const;
};

/// Points on S with the outward unit normal at each (the normal of the face or the gradient).
struct SurfaceSample
{
  PointList<3> Points;
  PointList<3> Normals;
};

class SurfaceOracle
{
public:
  virtual ~SurfaceOracle() = default;

  /// The region that holds S; the engine clips every dual edge to it.
  virtual Box3 Bounds() const = 0;

  /// Appends to hits every point where the segment [a, b] crosses S, ordered from a to b.
  /// Both ends are already inside Bounds().
  virtual void Intersect(const Vec3& a, const Vec3& b, std::vector<Vec3>& hits) const = 0;

  /// Intersect, with the label of the part of S each crossing is on (DelPSC: the 2-face).
  /// A crossing on the common boundary of two parts is reported once for each.
  virtual void IntersectLabeled(const Vec3& a, const Vec3& b, std::vector<Vec3>& hits,
    std::vector<std::uint32_t>& labels) const
  {
    const std::size_t first = hits.size();
    this->Intersect(a, b, hits);
    labels.resize(first);
    labels.resize(hits.size(), 0u);
  }

  /// Unit normal of S at (or nearest to) p, pointing out of the bounded side.
  virtual Vec3 OutwardNormal(const Vec3& p) const = 0;

  /// Points of S no farther than about `spacing` apart, with outward normals. Used for the
  /// initial points of refinement and for estimating the Lipschitz radius.
  virtual SurfaceSample Sample(double spacing) const = 0;
};

inline bool Box3::Clip(Vec3& a, Vec3& b) const
{
  // Parametrised from the end nearer the box: a dual edge can start at the circumcenter of a
  // nearly flat tetrahedron, 1e13 away, and a + t (b - a) would then lose every digit that
  // matters inside the box.
  const Vec3 middle = 0.5 * (this->Low + this->High);
  const bool swapped = (a - middle).squaredNorm() > (b - middle).squaredNorm();
  const Vec3 base = swapped ? b : a;
  const Vec3 other = swapped ? a : b;
  const double length = (other - base).norm();
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return length == 0.0 && this->Contains(base);
  }
  const Vec3 d = (other - base) / length;
  double t0 = 0.0;
  double t1 = length;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (d[axis] == 0.0)
    {
      if (base[axis] < this->Low[axis] || base[axis] > this->High[axis])
      {
        return false;
      }
      continue;
    }
    double tl = (this->Low[axis] - base[axis]) / d[axis];
    double th = (this->High[axis] - base[axis]) / d[axis];
    if (tl > th)
    {
      std::swap(tl, th);
    }
    t0 = std::max(t0, tl);
    t1 = std::min(t1, th);
    if (t0 > t1)
    {
      return false;
    }
  }
  const Vec3 first = base + t0 * d;
  const Vec3 second = base + t1 * d;
  a = swapped ? second : first;
  b = swapped ? first : second;
  return true;
}
} // namespace faithful
