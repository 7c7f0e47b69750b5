// SPDX-License-Identifier: GPL-3.0-or-later
// Deterministic insertion into a CGAL triangulation. CGAL's range constructors order the
// points by spatial_sort, which shuffles them with a generator seeded from the clock: the
// triangulation is the same, but its vertex and cell orders — and every greedy choice
// made while walking them — changed from one run to the next. Only CGAL translation
// units include this header.
#pragma once

#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <type_traits>
#include <utility>
#include <vector>

namespace faithful
{
/// Inserts (point, info) pairs along a Hilbert curve (CGAL's median policy, no
/// randomness), each located from the previous vertex. A point equal to an earlier one
/// keeps one vertex, whose info is the smallest of theirs.
template <class Kernel, class Triangulation, class Point, class Info>
void InsertAlongHilbertCurve(Triangulation& triangulation, std::vector<std::pair<Point, Info>> input)
{
  using Pair = std::pair<Point, Info>;
  using PointMap = CGAL::First_of_pair_property_map<Pair>;
  constexpr bool planar = std::is_same<Point, typename Kernel::Point_2>::value;
  using Traits = std::conditional_t<planar, CGAL::Spatial_sort_traits_adapter_2<Kernel, PointMap>,
    CGAL::Spatial_sort_traits_adapter_3<Kernel, PointMap>>;
  CGAL::hilbert_sort(input.begin(), input.end(), Traits(PointMap()));
  typename Triangulation::Vertex_handle hint;
  for (const Pair& entry : input)
  {
    const std::size_t before = triangulation.number_of_vertices();
    typename Triangulation::Vertex_handle v;
    if (hint == typename Triangulation::Vertex_handle())
    {
      v = triangulation.insert(entry.first);
    }
    else if constexpr (planar)
    {
      v = triangulation.insert(entry.first, hint->face());
    }
    else
    {
      v = triangulation.insert(entry.first, hint->cell());
    }
    if (v == typename Triangulation::Vertex_handle())
    {
      continue;
    }
    v->info() = triangulation.number_of_vertices() > before ? entry.second : std::min(v->info(), entry.second);
    hint = v;
  }
}
} // namespace faithful
