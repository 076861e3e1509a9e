// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The checks on the vertices alone: finite coordinates, no two vertices at
// exactly the same place (found by sorting, not by comparing all pairs) and
// no vertex that no cell uses.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_VERTEX_CHECKS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_VERTEX_CHECKS_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>
#include <CGAL/number_utils.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <algorithm>
#include <numeric>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Returns, for each vertex, whether its three coordinates are finite.
template <class Mesh>
std::vector<char> check_finite_coordinates(const Mesh& mesh, Defect_collector& defects)
{
  std::vector<char> finite(mesh.number_of_vertices(), 1);
  for(std::size_t v = 0; v < finite.size(); ++v) {
    const auto& p = mesh.point(Vertex_index(v));
    if(CGAL::is_finite(p.x()) && CGAL::is_finite(p.y()) && CGAL::is_finite(p.z()))
      continue;
    finite[v] = 0;
    defects.add(Defect_kind::non_finite_coordinate,
                [&] { return "vertex " + std::to_string(v) + " has a non-finite coordinate " + describe_point(p); });
  }
  return finite;
}

/// Vertices with exactly equal coordinates, found by sorting the finite
/// vertices lexicographically; each vertex equal to an earlier one is one defect.
template <class Mesh>
void check_duplicate_vertices(const Mesh& mesh, const std::vector<char>& finite, Defect_collector& defects)
{
  const auto less = typename Mesh::Geom_traits().less_xyz_3_object();
  const auto equal = typename Mesh::Geom_traits().equal_3_object();
  std::vector<Vertex_index> order;
  order.reserve(mesh.number_of_vertices());
  for(std::size_t v = 0; v < finite.size(); ++v)
    if(finite[v])
      order.push_back(Vertex_index(v));
  std::sort(order.begin(), order.end(), [&](Vertex_index a, Vertex_index b) {
    return less(mesh.point(a), mesh.point(b)) || (!less(mesh.point(b), mesh.point(a)) && a < b);
  });
  for(std::size_t i = 1; i < order.size(); ++i) {
    if(!equal(mesh.point(order[i - 1]), mesh.point(order[i])))
      continue;
    std::size_t first = i - 1;
    while(first > 0 && equal(mesh.point(order[first - 1]), mesh.point(order[i])))
      --first;
    defects.add(Defect_kind::duplicate_vertex, [&] {
      return "vertex " + std::to_string(order[i]) + " has the same coordinates as vertex " +
             std::to_string(order[first]) + " " + describe_point(mesh.point(order[i]));
    });
  }
}

/// Vertices that no (readable) cell uses.
template <class Mesh>
void check_unused_vertices(const Mesh& mesh, const Element_status& status, Defect_collector& defects)
{
  const Cell_numbering numbering(mesh);
  std::vector<char> used(mesh.number_of_vertices(), 0);
  for_each_cell_type([&](auto n) {
    constexpr int N = decltype(n)::value;
    const auto& cells = mesh.template cells<N>();
    for(std::size_t i = 0; i < cells.size(); ++i)
      if(status.cell_ok(numbering.template id<N>(i)))
        for(Vertex_index v : cells[i].vertices)
          used[v] = 1;
  });
  for(std::size_t v = 0; v < used.size(); ++v)
    if(!used[v])
      defects.add(Defect_kind::unused_vertex, [&] { return "vertex " + std::to_string(v) + " is used by no cell"; });
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_VERTEX_CHECKS_H
