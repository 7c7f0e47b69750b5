// SPDX-License-Identifier: GPL-3.0-or-later
#include "Common/TriangleMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace faithful
{
namespace
{
using EdgeKey = EdgeIndex::EdgeKey;

struct UnionFind
{
  std::vector<std::uint32_t> Parent;
  explicit UnionFind(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0u);
  }
  std::uint32_t Find(std::uint32_t x) { return FindRoot(this->Parent, x); }
  void Join(std::uint32_t a, std::uint32_t b) { this->Parent[this->Find(a)] = this->Find(b); }
};

/// +1 if triangle t traverses the directed edge a->b, -1 if b->a.
int Direction(const Triangle& t, std::uint32_t a, std::uint32_t b)
{
  for (int i = 0; i < 3; ++i)
  {
    if (t[i] == a && t[(i + 1) % 3] == b)
    {
      return 1;
    }
    if (t[i] == b && t[(i + 1) % 3] == a)
    {
      return -1;
    }
  }
  return 0;
}
} // namespace

MeshTopology AnalyzeTopology(const std::vector<Triangle>& triangles)
{
  MeshTopology topology;
  const EdgeIndex edges(triangles);
  std::uint32_t maxVertex = 0;
  for (const Triangle& t : triangles)
  {
    maxVertex = std::max({ maxVertex, t[0], t[1], t[2] });
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      ++topology.DegenerateTriangles;
    }
  }
  std::vector<char> used(triangles.empty() ? 0 : maxVertex + 1, 0);
  for (const Triangle& t : triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  topology.Vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  UnionFind triangleSets(triangles.size());
  edges.ForEachEdge([&](EdgeKey key, auto first, auto last) {
    const std::size_t count = static_cast<std::size_t>(last - first);
    ++topology.Edges;
    if (count == 1)
    {
      ++topology.BoundaryEdges;
    }
    else if (count > 2)
    {
      ++topology.NonManifoldEdges;
    }
    for (auto other = first + 1; other < last; ++other)
    {
      triangleSets.Join(first->second, other->second);
    }
    if (count == 2)
    {
      const auto [a, b] = EdgeIndex::Ends(key);
      if (Direction(triangles[first->second], a, b) == Direction(triangles[(first + 1)->second], a, b))
      {
        topology.Orientable = false; // only "consistently oriented" here; refined below
      }
    }
  });
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
  {
    topology.Components += triangleSets.Find(t) == t ? 1 : 0;
  }
  topology.EulerCharacteristic = static_cast<long>(topology.Vertices) -
    static_cast<long>(topology.Edges) + static_cast<long>(triangles.size());

  // A vertex is manifold when its triangles form one fan: the link edges (opposite the
  // vertex) are connected. Count link components per vertex with a union-find on triangles.
  // Fans as one array (vertex -> its triangles), links on the stack: a map and vectors per
  // vertex cost more than the rest of this function.
  const VertexFans fans(triangles, used.size(), [](std::uint32_t, int) { return true; });
  boost::container::small_vector<std::pair<std::uint32_t, std::uint32_t>, 32> byNeighbour;
  boost::container::small_vector<std::uint32_t, 16> parent;
  for (std::uint32_t v = 0; v < used.size(); ++v)
  {
    const std::uint32_t begin = fans.Start[v], size = fans.Start[v + 1] - begin;
    if (size < 2)
    {
      continue;
    }
    // (link vertex, fan position); triangles of the fan that share a link vertex are joined.
    byNeighbour.clear();
    for (std::uint32_t i = 0; i < size; ++i)
    {
      for (std::uint32_t w : triangles[fans.Triangles[begin + i]])
      {
        if (w != v)
        {
          byNeighbour.emplace_back(w, i);
        }
      }
    }
    std::sort(byNeighbour.begin(), byNeighbour.end());
    parent.resize(size);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) { return FindRoot(parent, x); };
    for (std::size_t k = 1; k < byNeighbour.size(); ++k)
    {
      if (byNeighbour[k].first == byNeighbour[k - 1].first)
      {
        parent[find(byNeighbour[k].second)] = find(byNeighbour[k - 1].second);
      }
    }
    std::size_t components = 0;
    for (std::uint32_t i = 0; i < size; ++i)
    {
      components += find(i) == i ? 1 : 0;
    }
    topology.NonManifoldVertices += components > 1 ? 1 : 0;
  }
  if (!topology.Orientable)
  {
    std::vector<Triangle> copy = triangles;
    std::vector<std::uint32_t> component;
    topology.Orientable = OrientConsistently(copy, component);
  }
  return topology;
}

bool OrientConsistently(std::vector<Triangle>& triangles, std::vector<std::uint32_t>& component)
{
  // Each vertex's triangles, ascending, each once (counting sort): the triangles across a
  // side ab of t are those of a's fan that have the side ab. No sorted edge list — its sort
  // and 20 bytes per side (first-touch page faults) were most of this function's time.
  std::uint32_t vertices = 0;
  for (const Triangle& tri : triangles)
  {
    vertices = std::max(vertices, std::max({ tri[0], tri[1], tri[2] }) + 1);
  }
  // A triangle that repeats a vertex is in that vertex's fan once.
  const VertexFans fans(triangles, vertices, [&triangles](std::uint32_t t, int i) {
    const Triangle& tri = triangles[t];
    return (i < 1 || tri[i] != tri[0]) && (i < 2 || tri[i] != tri[1]);
  });
  // How many sides of triangle u are the edge `key` (2 for a degenerate a, b, a).
  auto sidesOn = [&](std::uint32_t u, EdgeKey key) {
    const Triangle& tri = triangles[u];
    int count = 0;
    for (int i = 0; i < 3; ++i)
    {
      count += tri[i] != tri[(i + 1) % 3] && EdgeIndex::Key(tri[i], tri[(i + 1) % 3]) == key ? 1 : 0;
    }
    return count;
  };

  // Orientation spreads across manifold edges only: a triangle reached first across an
  // edge of three or more would be claimed without being oriented, and its flipped
  // neighbours then left as they are. Regions that meet at such edges are joined into one
  // component afterwards (numbered, as before, in the order of their first triangle).
  const std::uint32_t unset = ~0u;
  std::vector<std::uint32_t> region(triangles.size(), unset);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> joined; // across non-manifold edges
  bool orientable = true;
  std::vector<std::uint32_t> stack;
  std::uint32_t regions = 0;
  for (std::uint32_t seed = 0; seed < triangles.size(); ++seed)
  {
    if (region[seed] != unset)
    {
      continue;
    }
    region[seed] = regions;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i)
      {
        const std::uint32_t a = triangles[t][i], b = triangles[t][(i + 1) % 3];
        if (a == b)
        {
          continue;
        }
        const EdgeKey key = EdgeIndex::Key(a, b);
        // The triangles on the edge, each once per side on it (as an edge list lists them).
        boost::container::small_vector<std::uint32_t, 8> onEdge;
        std::size_t incidentCount = 0;
        for (std::uint32_t k = fans.Start[a]; k < fans.Start[a + 1]; ++k)
        {
          const std::uint32_t u = fans.Triangles[k];
          const Triangle& other = triangles[u];
          if (other[0] != b && other[1] != b && other[2] != b)
          {
            continue;
          }
          // Two distinct corners of a triangle are a side of it; a degenerate one (a, b, a)
          // has that side twice.
          const bool degenerate = other[0] == other[1] || other[1] == other[2] || other[2] == other[0];
          incidentCount += degenerate ? static_cast<std::size_t>(sidesOn(u, key)) : 1;
          if (u != t)
          {
            onEdge.push_back(u);
          }
        }
        for (const std::uint32_t u : onEdge)
        {
          if (incidentCount != 2)
          {
            joined.emplace_back(t, u);
          }
          else if (region[u] == unset)
          {
            region[u] = regions;
            // Across a manifold edge the neighbour must run b->a; flip it otherwise.
            if (Direction(triangles[u], a, b) == 1)
            {
              std::swap(triangles[u][0], triangles[u][1]);
            }
            stack.push_back(u);
          }
          else if (Direction(triangles[u], a, b) == 1)
          {
            orientable = false;
          }
        }
      }
    }
    ++regions;
  }
  std::vector<std::uint32_t> parent(regions);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& [t, u] : joined)
  {
    parent[FindRoot(parent, region[t])] = FindRoot(parent, region[u]);
  }
  std::vector<std::uint32_t> number(regions, unset);
  std::uint32_t components = 0;
  component.resize(triangles.size());
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
  {
    std::uint32_t& id = number[FindRoot(parent, region[t])];
    if (id == unset)
    {
      id = components++;
    }
    component[t] = id;
  }
  return orientable;
}

PointList<3> TriangleNormals(const TriangleMesh& mesh)
{
  PointList<3> normals(mesh.Triangles.size(), Vec3::Zero());
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const Triangle& tri = mesh.Triangles[t];
    const Vec3 n = (mesh.Points[tri[1]] - mesh.Points[tri[0]]).cross(mesh.Points[tri[2]] - mesh.Points[tri[0]]);
    const double norm = n.norm();
    if (norm > 0.0)
    {
      normals[t] = n / norm;
    }
  }
  return normals;
}

PointList<3> VertexNormals(const TriangleMesh& mesh)
{
  PointList<3> normals(mesh.Points.size(), Vec3::Zero());
  for (const Triangle& tri : mesh.Triangles)
  {
    // The unnormalised cross product weighs each triangle by twice its area.
    const Vec3 n = (mesh.Points[tri[1]] - mesh.Points[tri[0]]).cross(mesh.Points[tri[2]] - mesh.Points[tri[0]]);
    for (std::uint32_t v : tri)
    {
      normals[v] += n;
    }
  }
  for (Vec3& n : normals)
  {
    const double norm = n.norm();
    n = norm > 0.0 ? Vec3(n / norm) : Vec3::Zero();
  }
  return normals;
}

std::size_t CountSelfIntersections(const TriangleMesh& mesh, std::size_t limit)
{
  using K = CGAL::Epick;
  // Float boxes rounded outward (a superset of the overlapping pairs; the exact tests
  // decide) identified by their triangle's address: half the memory of double boxes with
  // an explicit id, and box_self_intersection_d copies them once more.
  using Box = CGAL::Box_intersection_d::Box_with_handle_d<float, 3, const Triangle*,
    CGAL::Box_intersection_d::ID_FROM_HANDLE>;
  auto point = [&](std::uint32_t v) {
    const Vec3& p = mesh.Points[v];
    return K::Point_3(p.x(), p.y(), p.z());
  };
  auto below = [](double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
  };
  auto above = [](double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  // Degenerate triangles are reported by the topology, not here: they get no box (once per
  // triangle, not once per candidate pair).
  LargeVector<Box> boxes;
  boxes.reserve(mesh.Triangles.size());
  for (const Triangle& tri : mesh.Triangles)
  {
    if (K::Triangle_3(point(tri[0]), point(tri[1]), point(tri[2])).is_degenerate())
    {
      continue;
    }
    float low[3], high[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const double a = mesh.Points[tri[0]][axis], b = mesh.Points[tri[1]][axis], c = mesh.Points[tri[2]][axis];
      low[axis] = below(std::min({ a, b, c }));
      high[axis] = above(std::max({ a, b, c }));
    }
    boxes.emplace_back(low, high, &tri);
  }
  std::size_t count = 0;
  struct Enough
  {
  };
  auto test = [&](const Box& boxA, const Box& boxB) {
    const Triangle& a = *boxA.handle();
    const Triangle& b = *boxB.handle();
    int shared = 0;
    int sharedA[3], sharedB[3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[i] == b[j])
        {
          sharedA[shared] = i;
          sharedB[shared] = j;
          ++shared;
        }
    const K::Triangle_3 ta(point(a[0]), point(a[1]), point(a[2]));
    const K::Triangle_3 tb(point(b[0]), point(b[1]), point(b[2]));
    bool intersects = false;
    if (shared == 0)
    {
      intersects = CGAL::do_intersect(ta, tb);
    }
    else if (shared == 1)
    {
      // Only the shared vertex may be common: the edge of each opposite it must miss the other.
      // Usually one triangle's other two vertices lie strictly on one side of the other's
      // plane (two orientation predicates), and then they meet at that vertex only.
      const int i = sharedA[0], j = sharedB[0];
      const K::Point_3 &a0 = ta[i], &a1 = ta[(i + 1) % 3], &a2 = ta[(i + 2) % 3];
      const K::Point_3 &b0 = tb[j], &b1 = tb[(j + 1) % 3], &b2 = tb[(j + 2) % 3];
      const CGAL::Orientation b1Side = CGAL::orientation(a0, a1, a2, b1);
      if (b1Side != CGAL::COPLANAR && b1Side == CGAL::orientation(a0, a1, a2, b2))
      {
        return;
      }
      const CGAL::Orientation a1Side = CGAL::orientation(b0, b1, b2, a1);
      if (a1Side != CGAL::COPLANAR && a1Side == CGAL::orientation(b0, b1, b2, a2))
      {
        return;
      }
      const K::Segment_3 oppositeA(point(a[(i + 1) % 3]), point(a[(i + 2) % 3]));
      const K::Segment_3 oppositeB(point(b[(j + 1) % 3]), point(b[(j + 2) % 3]));
      intersects = CGAL::do_intersect(oppositeA, tb) || CGAL::do_intersect(oppositeB, ta);
    }
    else if (shared == 2)
    {
      // Sharing an edge: they overlap only if coplanar with both apexes on the same side.
      const int apexA = 3 - sharedA[0] - sharedA[1];
      const int apexB = 3 - sharedB[0] - sharedB[1];
      const K::Point_3 p = point(a[sharedA[0]]), q = point(a[sharedA[1]]);
      const K::Point_3 r = point(a[apexA]), s = point(b[apexB]);
      intersects = CGAL::coplanar(p, q, r, s) &&
        CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
    }
    else
    {
      intersects = true; // the same triangle twice
    }
    if (intersects && ++count >= limit)
    {
      throw Enough{};
    }
  };
  try
  {
    // Cutoff as in CGAL's own self-intersection test (Polygon_mesh_processing): below 2000
    // boxes a range is scanned rather than split further (the default 10 is ~2x slower here).
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test, std::ptrdiff_t(2000));
  }
  catch (const Enough&)
  {
  }
  return count;
}
} // namespace faithful
