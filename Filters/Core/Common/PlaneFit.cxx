// SPDX-License-Identifier: GPL-3.0-or-later
#include "Common/PlaneFit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace faithful
{
PrincipalAxes ComputePrincipalAxes(const PointList<3>& points, double scale)
{
  PrincipalAxes axes;
  if (points.empty())
  {
    return axes;
  }
  for (const Vec3& p : points)
  {
    axes.Centroid += p;
  }
  axes.Centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points)
  {
    const Vec3 d = (p - axes.Centroid) / scale;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  axes.Spread = solver.eigenvalues();
  axes.Axes = solver.eigenvectors();
  return axes;
}

PlaneFrame FitPlane(const PointList<3>& points)
{
  PlaneFrame frame;
  if (points.empty())
  {
    return frame;
  }
  Vec3 low = points.front();
  Vec3 high = points.front();
  for (const Vec3& p : points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  frame.Diagonal = (high - low).norm();
  // Covariance in units of the diagonal, for conditioning at any magnitude.
  const PrincipalAxes axes = ComputePrincipalAxes(points, frame.Diagonal > 0.0 ? frame.Diagonal : 1.0);
  frame.Origin = axes.Centroid;
  if (frame.Diagonal == 0.0)
  {
    return frame;
  }
  const Eigen::Vector3d values = axes.Spread.cwiseMax(0.0); // ascending
  frame.Flatness = values(2) > 0.0 ? std::sqrt(values(1) / values(2)) : 0.0;
  Vec3 normal = axes.Axes.col(0);
  // A plane z = const keeps the input's axes.
  if (std::abs(normal.z()) > 1.0 - 1e-12)
  {
    normal = normal.z() > 0 ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
    frame.U = Vec3::UnitX();
    frame.V = normal.cross(frame.U);
  }
  else
  {
    frame.U = axes.Axes.col(2);
    frame.V = normal.cross(frame.U);
  }
  frame.Normal = normal;
  for (const Vec3& p : points)
  {
    frame.MaxDeviation = std::max(frame.MaxDeviation, std::abs((p - frame.Origin).dot(normal)));
  }
  return frame;
}
} // namespace faithful
