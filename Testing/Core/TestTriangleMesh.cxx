// SPDX-License-Identifier: GPL-3.0-or-later
// Topology of triangle meshes (Common/TriangleMesh): exact counts on meshes where they are
// known, including the non-manifold cases every filter reports on.
#include "Common/TriangleMesh.h"
#include "Polyhedra.h"

#include <gtest/gtest.h>

namespace faithful
{
namespace
{
/// The cube's triangles again, every vertex id shifted by `offset`.
std::vector<Triangle> Shifted(const std::vector<Triangle>& triangles, std::uint32_t offset)
{
  std::vector<Triangle> shifted = triangles;
  for (Triangle& t : shifted)
  {
    for (std::uint32_t& v : t)
    {
      v += offset;
    }
  }
  return shifted;
}
} // namespace

TEST(MeshTopology, ClosedCube)
{
  const MeshTopology topology = AnalyzeTopology(test::UnitCube().Triangles);
  EXPECT_EQ(topology.Vertices, 8u);
  EXPECT_EQ(topology.Edges, 18u);
  EXPECT_EQ(topology.EulerCharacteristic, 2);
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_EQ(topology.BoundaryEdges, 0u);
  EXPECT_EQ(topology.NonManifoldEdges, 0u);
  EXPECT_EQ(topology.NonManifoldVertices, 0u);
  EXPECT_TRUE(topology.Orientable);
  EXPECT_TRUE(topology.IsClosedManifold());
}

TEST(MeshTopology, TwoCubesPinchedAtOneVertex)
{
  // The second cube's vertex 7 is the first cube's vertex 0: two fans meet there.
  const std::vector<Triangle> cube = test::UnitCube().Triangles;
  std::vector<Triangle> triangles = cube;
  for (Triangle t : Shifted(cube, 8))
  {
    for (std::uint32_t& v : t)
    {
      v = v == 15 ? 0u : v;
    }
    triangles.push_back(t);
  }
  const MeshTopology topology = AnalyzeTopology(triangles);
  EXPECT_EQ(topology.Vertices, 15u);
  EXPECT_EQ(topology.EulerCharacteristic, 3);
  EXPECT_EQ(topology.Components, 2u); // joined through a vertex, not an edge
  EXPECT_EQ(topology.BoundaryEdges, 0u);
  EXPECT_EQ(topology.NonManifoldEdges, 0u);
  EXPECT_EQ(topology.NonManifoldVertices, 1u);
  EXPECT_FALSE(topology.IsClosedManifold());
}

TEST(MeshTopology, OpenFanIsManifoldWithBoundary)
{
  // Four triangles around vertex 0, the fan not closed: boundary, but one fan per vertex.
  const std::vector<Triangle> triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 5 } };
  const MeshTopology topology = AnalyzeTopology(triangles);
  EXPECT_EQ(topology.Vertices, 6u);
  EXPECT_EQ(topology.Edges, 9u);
  EXPECT_EQ(topology.BoundaryEdges, 6u);
  EXPECT_EQ(topology.NonManifoldVertices, 0u);
  EXPECT_EQ(topology.Components, 1u);
  EXPECT_EQ(topology.EulerCharacteristic, 1);
}

TEST(MeshTopology, FinIsANonManifoldEdge)
{
  const MeshTopology topology = AnalyzeTopology(test::CubeWithFin().Triangles);
  EXPECT_EQ(topology.NonManifoldEdges, 1u);
  EXPECT_EQ(topology.BoundaryEdges, 3u); // the fin's other three edges
  EXPECT_FALSE(topology.IsClosedManifold());
}
} // namespace faithful
