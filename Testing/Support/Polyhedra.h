// SPDX-License-Identifier: GPL-3.0-or-later
// Small closed polyhedra the core tests build by hand.
#pragma once

#include "Common/TriangleMesh.h"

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
} // namespace faithful::test
