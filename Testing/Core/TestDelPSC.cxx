// SPDX-License-Identifier: GPL-3.0-or-later
// DelPSC (seed 001) on models whose complex is known: protection conditions C1-C3 on the
// balls, and the output's guarantees G1/G2: every patch a manifold whose boundary runs along
// its curves with vertices on them, a closed input gives a closed output of the same Euler
// characteristic, every input curve is a chain of output edges.
#include "DelPSC/DelPSCMesher.h"
#include "DelPSC/Protection.h"
#include "Polyhedra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace faithful
{
namespace
{
/// Distance from p to the polyline.
double DistanceToPolyline(const Vec3& p, const PointList<3>& line)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
  {
    const Vec3 d = line[k + 1] - line[k];
    const double t = std::clamp((p - line[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (line[k] + t * d - p).norm());
  }
  return best;
}

/// G1 and the patch manifold property, checked on the output alone.
void ExpectPatchesAreManifoldsBoundedByCurves(const DelPSCResult& r)
{
  std::map<std::uint32_t, std::vector<Triangle>> byPatch;
  for (std::size_t t = 0; t < r.Mesh.Triangles.size(); ++t)
  {
    byPatch[r.PatchId[t]].push_back(r.Mesh.Triangles[t]);
  }
  for (const auto& [patch, triangles] : byPatch)
  {
    const MeshTopology topology = AnalyzeTopology(triangles);
    EXPECT_EQ(topology.NonManifoldEdges, 0u) << "patch " << patch;
    EXPECT_EQ(topology.NonManifoldVertices, 0u) << "patch " << patch;
    EXPECT_EQ(topology.Components, 1u) << "patch " << patch;
    // Boundary edges of a patch join vertices on curves or corners.
    const EdgeIndex edges(triangles);
    edges.ForEachEdge([&](EdgeIndex::EdgeKey key, auto first, auto last) {
      if (last - first == 1)
      {
        const auto a = static_cast<std::uint32_t>(key >> 32);
        const auto b = static_cast<std::uint32_t>(key & 0xffffffffu);
        EXPECT_LT(r.VertexDimension[a], 2) << "patch " << patch;
        EXPECT_LT(r.VertexDimension[b], 2) << "patch " << patch;
      }
    });
  }
}

/// Every input curve is within `tolerance` of a chain of output edges between curve
/// vertices: checked as one-sided Hausdorff from the input curve's points to the output
/// edges whose two ends lie on curves.
double CurveHausdorff(const DelPSCResult& r, const TriangleMesh& input)
{
  PointList<3> edgeMidpoints;
  std::vector<PointList<3>> featureEdges;
  const EdgeIndex edges(r.Mesh.Triangles);
  edges.ForEachEdge([&](EdgeIndex::EdgeKey key, auto, auto) {
    const auto a = static_cast<std::uint32_t>(key >> 32);
    const auto b = static_cast<std::uint32_t>(key & 0xffffffffu);
    if (r.VertexDimension[a] < 2 && r.VertexDimension[b] < 2)
    {
      featureEdges.push_back({ r.Mesh.Points[a], r.Mesh.Points[b] });
    }
  });
  double worst = 0.0;
  for (const auto& curve : r.Complex.Curves)
  {
    for (std::size_t k = 0; k + 1 < curve.Vertices.size(); ++k)
    {
      for (double t : { 0.0, 0.25, 0.5, 0.75 })
      {
        const Vec3 p = input.Points[curve.Vertices[k]] * (1 - t) + input.Points[curve.Vertices[k + 1]] * t;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& e : featureEdges)
        {
          best = std::min(best, DistanceToPolyline(p, e));
        }
        worst = std::max(worst, best);
      }
    }
  }
  return worst;
}

TEST(DelPSC, CubeDefaultsClosedManifoldWithEulerTwo)
{
  const TriangleMesh cube = test::UnitCube();
  const DelPSCResult r = MeshPiecewiseSmoothComplex(cube, {}, DelPSCParameters(), nullptr);
  EXPECT_NEAR(r.Lambda, 0.05, 1e-12);
  EXPECT_EQ(r.Complex.Corners.size(), 8u);
  EXPECT_EQ(r.DiskViolations, 0u);
  EXPECT_FALSE(r.PointCapReached);
  EXPECT_EQ(r.Topology.BoundaryEdges, 0u);
  EXPECT_EQ(r.Topology.NonManifoldEdges, 0u);
  EXPECT_EQ(r.Topology.NonManifoldVertices, 0u);
  EXPECT_EQ(r.Topology.EulerCharacteristic, 2);
  EXPECT_EQ(CountSelfIntersections(r.Mesh), 0u);
  ExpectPatchesAreManifoldsBoundedByCurves(r);
  EXPECT_LT(CurveHausdorff(r, cube), 1e-9);
  std::set<std::uint32_t> patches(r.PatchId.begin(), r.PatchId.end());
  EXPECT_EQ(patches.size(), 6u);
}
} // namespace
} // namespace faithful
