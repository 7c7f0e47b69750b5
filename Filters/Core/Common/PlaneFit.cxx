// SPDX-License-Identifier: GPL-3.0-or-later
#include "Common/PlaneFit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace faithful
{
PlaneFrame FitPlane(const PointList<3>& points)
{
  PlaneFrame frame;
  if (points.empty())
  {
    return frame;
  }
  Vec3 low = points.front();
  Vec3 high = points.front();
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
    sum += p;
  }
  frame.Diagonal = (high - low).norm();
  frame.Origin = sum / static_cast<double>(points.size());
  if (frame.Diagonal == 0.0)
  {
    return frame;
  }
  // Covariance in units of the diagonal, for conditioning at any magnitude.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points)
  {
    const Vec3 d = (p - frame.Origin) / frame.Diagonal;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d values = solver.eigenvalues().cwiseMax(0.0); // ascending
  frame.Flatness = values(2) > 0.0 ? std::sqrt(values(1) / values(2)) : 0.0;
  Vec3 normal = solver.eigenvectors().col(0);
  // A plane z = const keeps the input's axes.
  if (std::abs(normal.z()) > 1.0 - 1e-12)
  {
    normal = normal.z() > 0 ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
    frame.U = Vec3::UnitX();
    frame.V = normal.cross(frame.U);
  }
  else
  {
    frame.U = solver.eigenvectors().col(2);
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
