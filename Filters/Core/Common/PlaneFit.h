// SPDX-License-Identifier: GPL-3.0-or-later
// Least-squares plane of a 3D point set, for filters whose theory lives in a plane, and
// the principal axes it is made of (also the surfaces' slab directions).
#pragma once

#include "Common/Geometry.h"

#include <Eigen/Eigenvalues>

namespace faithful
{
struct PlaneFrame
{
  Vec3 Origin = Vec3::Zero();
  /// Orthonormal in-plane axes and the plane normal (right-handed).
  Vec3 U = Vec3::UnitX();
  Vec3 V = Vec3::UnitY();
  Vec3 Normal = Vec3::UnitZ();
  /// Largest distance of a point from the plane.
  double MaxDeviation = 0.0;
  /// Bounding-box diagonal of the points.
  double Diagonal = 0.0;
  /// Spread across the best line relative to the spread along it (0 = collinear).
  double Flatness = 0.0;

  Vec2 ToPlane(const Vec3& p) const { return Vec2((p - this->Origin).dot(this->U), (p - this->Origin).dot(this->V)); }
  Vec3 FromPlane(const Vec2& q) const { return this->Origin + q.x() * this->U + q.y() * this->V; }
  Vec3 DirectionFromPlane(const Vec2& d) const { return d.x() * this->U + d.y() * this->V; }
};

/// Centroid and principal axes of a point set: eigenvalues ascending (Spread) with their
/// unit eigenvectors (columns of Axes), of the covariance of (p - Centroid) / scale (a
/// scale of the points' size keeps it well conditioned at any magnitude).
struct PrincipalAxes
{
  Vec3 Centroid = Vec3::Zero();
  Eigen::Vector3d Spread = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
};
PrincipalAxes ComputePrincipalAxes(const PointList<3>& points, double scale = 1.0);

/// Principal-component plane through the centroid. When the input is already in a plane
/// z = const, the frame keeps the x and y axes (up to the sign of the normal kept +z) so
/// that output coordinates are not rotated needlessly.
PlaneFrame FitPlane(const PointList<3>& points);
} // namespace faithful
