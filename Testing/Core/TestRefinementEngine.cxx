// SPDX-License-Identifier: GPL-3.0-or-later
// The restricted-Delaunay refinement engine shared by the meshers: its incremental
// maintenance gives exactly the restricted facets a full rebuild gives (after insertions
// and after removals), and the weighted engine with zero weights is the unweighted one.
#include "ImplicitShapes.h"
#include "RestrictedDelaunay/ImplicitSurfaceOracle.h"
#include "RestrictedDelaunay/RefinementEngine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace faithful
{
namespace
{
/// Restricted facets as sorted triples of vertex positions' ranks (positions identify
/// vertices across two triangulations of the same points).
template <class Engine>
std::set<std::array<std::array<double, 3>, 3>> FacetSet(const Engine& engine)
{
  std::set<std::array<std::array<double, 3>, 3>> facets;
  for (const auto& entry : engine.GetRestricted())
  {
    std::array<std::array<double, 3>, 3> f;
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 p = Engine::Position(entry.first[k]);
      f[k] = { p.x(), p.y(), p.z() };
    }
    std::sort(f.begin(), f.end());
    facets.insert(f);
  }
  return facets;
}

PointList<3> SpherePoints(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  PointList<3> points;
  for (std::size_t i = 0; i < n; ++i)
  {
    Vec3 p(normal(rng), normal(rng), normal(rng));
    points.push_back(p.normalized() * (1.0 + 0.02 * (i % 3)));
  }
  return points;
}

template <class Kind>
std::vector<typename Kind::Site> Sites(const PointList<3>& points)
{
  std::vector<typename Kind::Site> sites;
  for (const Vec3& p : points)
  {
    sites.push_back(Kind::MakeSite(p, 0.0));
  }
  return sites;
}

const auto NeverBad = [](const auto&) { return 0.0; };
} // namespace

TEST(RefinementEngine, IncrementalEqualsRebuild)
{
  const test::ImplicitShape sphere = test::Sphere();
  ImplicitSurfaceOracle oracle(sphere.Function, {}, sphere.Bounds);
  oracle.SetMarchingStep(0.01);
  const PointList<3> points = SpherePoints(600, 7);
  using Engine = rdt::RefinementEngine<rdt::Delaunay>;
  Engine incremental(oracle, NeverBad);
  ASSERT_TRUE(incremental.InsertInitial(Sites<rdt::Delaunay>(PointList<3>(points.begin(), points.begin() + 100))));
  for (std::size_t i = 100; i < points.size(); ++i)
  {
    incremental.Insert(rdt::Delaunay::MakeSite(points[i], 0.0));
  }
  Engine rebuilt(oracle, NeverBad);
  ASSERT_TRUE(rebuilt.InsertInitial(Sites<rdt::Delaunay>(points)));
  EXPECT_GT(rebuilt.GetRestricted().size(), 1000u);
  EXPECT_EQ(FacetSet(incremental), FacetSet(rebuilt));

  // Removal: every third inserted vertex goes, and the restricted facets follow.
  std::vector<Engine::VertexHandle> doomed;
  PointList<3> kept;
  for (auto v = incremental.GetTriangulation().finite_vertices_begin();
       v != incremental.GetTriangulation().finite_vertices_end(); ++v)
  {
    if (v->info() % 3 == 0)
    {
      doomed.emplace_back(v);
    }
    else
    {
      kept.push_back(Engine::Position(v));
    }
  }
  for (const auto& v : doomed)
  {
    incremental.Remove(v);
  }
  Engine rebuiltAfterRemoval(oracle, NeverBad);
  ASSERT_TRUE(rebuiltAfterRemoval.InsertInitial(Sites<rdt::Delaunay>(kept)));
  EXPECT_EQ(FacetSet(incremental), FacetSet(rebuiltAfterRemoval));
}

TEST(RefinementEngine, ZeroWeightsAreUnweighted)
{
  const test::ImplicitShape torus = test::Torus();
  ImplicitSurfaceOracle oracle(torus.Function, {}, torus.Bounds);
  oracle.SetMarchingStep(0.01);
  PointList<3> points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 16; ++j)
    {
      const double u = 2.0 * 3.14159265358979323846 * (i + 0.37 * (j % 2)) / 40.0;
      const double v = 2.0 * 3.14159265358979323846 * j / 16.0;
      points.emplace_back((1.0 + 0.4 * std::cos(v)) * std::cos(u), (1.0 + 0.4 * std::cos(v)) * std::sin(u), 0.4 * std::sin(v));
    }
  rdt::RefinementEngine<rdt::Delaunay> plain(oracle, NeverBad);
  rdt::RefinementEngine<rdt::Regular> weighted(oracle, NeverBad);
  ASSERT_TRUE(plain.InsertInitial(Sites<rdt::Delaunay>(points)));
  ASSERT_TRUE(weighted.InsertInitial(Sites<rdt::Regular>(points)));
  EXPECT_GT(plain.GetRestricted().size(), 1000u);
  EXPECT_EQ(FacetSet(plain), FacetSet(weighted));
  // The restricted facets of a dense sample of the torus form a closed surface of χ = 0.
  const auto mesh = plain.Extract();
  const MeshTopology topology = AnalyzeTopology(mesh.Mesh.Triangles);
  EXPECT_TRUE(topology.IsClosedManifold());
  EXPECT_EQ(topology.EulerCharacteristic, 0);
}
} // namespace faithful
