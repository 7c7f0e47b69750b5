// SPDX-License-Identifier: GPL-3.0-or-later
// Small closed polyhedra the core tests build by hand.
#pragma once

#include "Common/TriangleMesh.h"

#include <cmath>

namespace faithful::test
{
/// The unit cube [0, 1]³, 12 triangles oriented outward.
inline TriangleMesh UnitCube()
{
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i)
  {
    cube.Points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    cube.Triangles.push_back({ std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2]) });
    cube.Triangles.push_back({ std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3]) });
  }
  return cube;
}
/// A closed cylinder: side of `around` x `rings` quads, two fan caps.
inline TriangleMesh Cylinder(std::uint32_t around, std::uint32_t rings)
{
  TriangleMesh mesh;
  for (std::uint32_t r = 0; r <= rings; ++r)
    for (std::uint32_t a = 0; a < around; ++a)
    {
      const double t = 2.0 * 3.14159265358979323846 * a / around;
      mesh.Points.emplace_back(std::cos(t), std::sin(t), static_cast<double>(r) / rings);
    }
  auto id = [&](std::uint32_t r, std::uint32_t a) { return r * around + a % around; };
  for (std::uint32_t r = 0; r < rings; ++r)
    for (std::uint32_t a = 0; a < around; ++a)
    {
      mesh.Triangles.push_back({ id(r, a), id(r, a + 1), id(r + 1, a + 1) });
      mesh.Triangles.push_back({ id(r, a), id(r + 1, a + 1), id(r + 1, a) });
    }
  const auto bottom = static_cast<std::uint32_t>(mesh.Points.size());
  mesh.Points.emplace_back(0.0, 0.0, 0.0);
  const auto top = static_cast<std::uint32_t>(mesh.Points.size());
  mesh.Points.emplace_back(0.0, 0.0, 1.0);
  for (std::uint32_t a = 0; a < around; ++a)
  {
    mesh.Triangles.push_back({ bottom, id(0, a + 1), id(0, a) });
    mesh.Triangles.push_back({ top, id(rings, a), id(rings, a + 1) });
  }
  return mesh;
}
} // namespace faithful::test
