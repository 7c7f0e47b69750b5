// SPDX-License-Identifier: GPL-3.0-or-later
// What the cores do with inputs before their algorithms: far outliers left out
// (FindFarOutliers) and meshes welded to the points their triangles use (WeldInputMesh).
#include "Common/FarOutliers.h"
#include "Common/InputMesh.h"
#include "Polyhedra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace faithful
{
namespace
{
PointList<3> SphereSample(std::size_t n, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss;
  PointList<3> points;
  for (std::size_t i = 0; i < n; ++i)
  {
    points.push_back(Vec3(gauss(random), gauss(random), gauss(random)).normalized());
  }
  return points;
}

std::size_t FirstTriangleWith(const TriangleMesh& mesh, std::uint32_t vertex)
{
  std::size_t t = 0;
  while (mesh.Triangles[t][0] != vertex && mesh.Triangles[t][1] != vertex && mesh.Triangles[t][2] != vertex)
  {
    ++t;
  }
  return t;
}
} // namespace

TEST(FarOutliers, FarSamplesAreFoundExactlyAndInvariantly)
{
  PointList<3> points = SphereSample(5000, 1);
  const std::vector<std::uint32_t> none = FindFarOutliers(points);
  EXPECT_TRUE(none.empty());
  points.insert(points.begin() + 10, Vec3(1e30, 0, 0));
  points.push_back(Vec3(-3e5, 2e5, 1e5));
  points.push_back(Vec3(0, 0, std::numeric_limits<double>::max() / 2));
  const std::vector<std::uint32_t> expected = { 10, 5001, 5002 };
  EXPECT_EQ(FindFarOutliers(points), expected);
  // Translation, uniform scaling (1e-3, 1e3) and an axis permutation change nothing.
  for (const double scale : { 1e-3, 1e3 })
  {
    PointList<3> moved;
    for (const Vec3& p : points)
    {
      moved.push_back(scale * Vec3(p.z(), p.x(), p.y()) + Vec3(7.0, -3.0, 1e3) * scale);
    }
    EXPECT_EQ(FindFarOutliers(moved), expected) << scale;
  }
  std::vector<std::uint32_t> kept;
  const PointList<3> near = WithoutFarOutliers(points, expected, kept);
  ASSERT_EQ(near.size(), 5000u);
  EXPECT_EQ(kept[10], 11u);
  EXPECT_EQ(near[10], points[11]);
}

TEST(FarOutliers, ElongatedShapesAndCloseOutliersStay)
{
  // A rod 1000 times longer than thick, sampled unevenly (denser at one end): no gap.
  PointList<2> rod;
  for (int i = 0; i < 4000; ++i)
  {
    const double t = std::pow(i / 4000.0, 3.0);
    rod.emplace_back(1000.0 * t, std::sin(i * 1.3));
  }
  EXPECT_TRUE(FindFarOutliers(rod).empty());
  // Outliers within ten times the model's size are the pruning's business, not this.
  PointList<3> points = SphereSample(2000, 2);
  points.emplace_back(9.0, 0.0, 0.0);
  EXPECT_TRUE(FindFarOutliers(points).empty());
  // A small cluster over two orders of magnitude beyond the farthest other sample is far;
  // ratio <= 0 keeps everything.
  for (int i = 0; i < 50; ++i)
  {
    points.push_back(Vec3(5000.0, 0.0, 0.0) + 0.01 * points[i]);
  }
  EXPECT_EQ(FindFarOutliers(points).size(), 50u);
  EXPECT_TRUE(FindFarOutliers(points, 0.0).empty());
  // Fewer than 8 samples, or most of them on one point: nothing is far.
  EXPECT_TRUE(FindFarOutliers(PointList<3>(5, Vec3(1e30, 0, 0))).empty());
  PointList<3> same(100, Vec3(1, 2, 3));
  same.emplace_back(1e30, 0, 0);
  EXPECT_TRUE(FindFarOutliers(same).empty());
}

TEST(InputMesh, WeldsUsedPointsOnly)
{
  const TriangleMesh cube = test::UnitCube();
  // A welded mesh of used points is unchanged.
  const WeldedMesh same = WeldInputMesh(cube);
  EXPECT_EQ(same.Mesh.Points, cube.Points);
  EXPECT_EQ(same.Mesh.Triangles, cube.Triangles);
  EXPECT_EQ(same.UnusedPoints + same.MergedPoints + same.RepeatedVertexTriangles, 0u);
  // Unused points at 1e30 and NaN are ignored; a duplicate corner is merged into the
  // first; a triangle made degenerate by the welding is dropped.
  TriangleMesh messy = cube;
  messy.Points.push_back(Vec3(1e30, 0, 0));
  messy.Points.push_back(Vec3(std::nan(""), 0, 0));
  messy.Points.push_back(cube.Points[2]);
  const std::uint32_t copy = static_cast<std::uint32_t>(messy.Points.size() - 1);
  for (std::uint32_t& v : messy.Triangles[FirstTriangleWith(cube, 2)])
  {
    v = v == 2 ? copy : v;
  }
  messy.Triangles.push_back({ 2, copy, 0 });
  const WeldedMesh welded = WeldInputMesh(messy);
  EXPECT_EQ(welded.UnusedPoints, 2u);
  EXPECT_EQ(welded.MergedPoints, 1u);
  EXPECT_EQ(welded.RepeatedVertexTriangles, 1u);
  EXPECT_EQ(welded.Mesh.Points, cube.Points);
  EXPECT_EQ(welded.Mesh.Triangles, cube.Triangles);
  EXPECT_EQ(welded.SourceTriangle.size(), cube.Triangles.size());
  EXPECT_TRUE(AnalyzeTopology(welded.Mesh.Triangles).IsClosedManifold());
  // A used NaN point and a missing point are errors.
  TriangleMesh broken = cube;
  broken.Points[0].x() = std::nan("");
  EXPECT_THROW(WeldInputMesh(broken), InputError);
  broken = cube;
  broken.Triangles.push_back({ 0, 1, 99 });
  EXPECT_THROW(WeldInputMesh(broken), InputError);
}
} // namespace faithful
