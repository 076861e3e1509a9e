// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The first check: every cell and boundary face refers to existing vertices,
// none twice. Elements that fail it are left out of every later check (they
// cannot be read), so a broken index never reaches a predicate.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_ELEMENT_INDICES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_ELEMENT_INDICES_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <sstream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Which elements the later checks may read. `geometry_ok` also needs finite
/// coordinates at every vertex of the element.
struct Element_status
{
  std::vector<char> cell_indices_ok, cell_geometry_ok;         // by cell number (Cell_numbering)
  std::vector<char> boundary_indices_ok[2], boundary_geometry_ok[2]; // [0] triangles, [1] quadrilaterals

  bool cell_ok(std::size_t id) const { return cell_indices_ok[id] != 0; }
  bool cell_measurable(std::size_t id) const { return cell_geometry_ok[id] != 0; }
  bool boundary_ok(int number_of_vertices, std::size_t i) const
  {
    return boundary_indices_ok[number_of_vertices - 3][i] != 0;
  }
  bool boundary_measurable(int number_of_vertices, std::size_t i) const
  {
    return boundary_geometry_ok[number_of_vertices - 3][i] != 0;
  }
};

template <class Array>
std::string element_index_problem(const Array& vertices, int n, std::size_t number_of_vertices, bool& out_of_range)
{
  std::ostringstream out;
  out_of_range = false;
  for(int i = 0; i < n; ++i)
    if(std::size_t(vertices[i]) >= number_of_vertices) {
      out_of_range = true;
      out << "refers to vertex " << vertices[i] << ", but the mesh has " << number_of_vertices << " vertices";
      return out.str();
    }
  for(int i = 0; i < n; ++i)
    for(int j = i + 1; j < n; ++j)
      if(vertices[i] == vertices[j]) {
        out << "lists vertex " << vertices[i] << " twice (positions " << i << " and " << j << ")";
        return out.str();
      }
  return std::string();
}

template <class Array>
bool has_index_problem(const Array& vertices, int n, std::size_t number_of_vertices)
{
  for(int i = 0; i < n; ++i) {
    if(std::size_t(vertices[i]) >= number_of_vertices)
      return true;
    for(int j = i + 1; j < n; ++j)
      if(vertices[i] == vertices[j])
        return true;
  }
  return false;
}

/// Checks the indices of every cell and boundary face; `finite[v]` tells
/// whether vertex `v` has finite coordinates.
template <class Mesh>
Element_status check_element_indices(const Mesh& mesh, const std::vector<char>& finite, Defect_collector& defects)
{
  const Cell_numbering numbering(mesh);
  const std::size_t nv = mesh.number_of_vertices();
  Element_status status;
  status.cell_indices_ok.assign(numbering.number_of_cells(), 0);
  status.cell_geometry_ok.assign(numbering.number_of_cells(), 0);

  auto report = [&](const auto& vertices, int n, auto describe) {
    if(!has_index_problem(vertices, n, nv))
      return true;
    bool out_of_range = false;
    const std::string problem = element_index_problem(vertices, n, nv, out_of_range);
    defects.add(out_of_range ? Defect_kind::index_out_of_range : Defect_kind::repeated_vertex_in_cell,
                [&] { return describe() + " " + problem; });
    return false;
  };
  auto all_finite = [&](const auto& vertices, int n) {
    for(int i = 0; i < n; ++i)
      if(!finite[vertices[i]])
        return false;
    return true;
  };

  for_each_cell_type([&](auto n) {
    constexpr int N = decltype(n)::value;
    const auto& cells = mesh.template cells<N>();
    for(std::size_t i = 0; i < cells.size(); ++i) {
      const std::size_t id = numbering.template id<N>(i);
      if(report(cells[i].vertices, N, [&] { return describe_cell(mesh, cell_type_of(N), i); })) {
        status.cell_indices_ok[id] = 1;
        status.cell_geometry_ok[id] = all_finite(cells[i].vertices, N);
      }
    }
  });

  auto boundary = [&](const auto& faces, int n) {
    auto& indices_ok = status.boundary_indices_ok[n - 3];
    auto& geometry_ok = status.boundary_geometry_ok[n - 3];
    indices_ok.assign(faces.size(), 0);
    geometry_ok.assign(faces.size(), 0);
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(report(faces[i].vertices, n, [&] { return describe_boundary_face(mesh, n, i); })) {
        indices_ok[i] = 1;
        geometry_ok[i] = all_finite(faces[i].vertices, n);
      }
  };
  boundary(mesh.boundary_triangles(), 3);
  boundary(mesh.boundary_quadrilaterals(), 4);
  return status;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_ELEMENT_INDICES_H
