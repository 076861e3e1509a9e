// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the checks walk over the elements of a Hybrid_mesh_3: one number per
// cell across the three cell types, a loop over the cell types, and the
// names of cells and boundary faces in defect messages.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_ELEMENTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_ELEMENTS_H

#include <CGAL/Hybrid_mesh_3.h>

#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The cell type of the cells of `N` vertices.
constexpr Cell_type cell_type_of(int number_of_vertices)
{
  return number_of_vertices == 4 ? Cell_type::tetrahedron
                                 : (number_of_vertices == 5 ? Cell_type::pyramid : Cell_type::prism);
}

/// Calls `f(std::integral_constant<int, N>())` for N = 4, 5, 6 (tetrahedra, pyramids, prisms).
template <class F>
void for_each_cell_type(F&& f)
{
  f(std::integral_constant<int, 4>());
  f(std::integral_constant<int, 5>());
  f(std::integral_constant<int, 6>());
}

/// One number per cell: the tetrahedra first, then the pyramids, then the prisms.
struct Cell_numbering
{
  std::size_t offset[4] = {0, 0, 0, 0}; // first number of each type; offset[3] = number of cells

  template <class Mesh>
  explicit Cell_numbering(const Mesh& mesh)
  {
    offset[1] = mesh.tetrahedra().size();
    offset[2] = offset[1] + mesh.pyramids().size();
    offset[3] = offset[2] + mesh.prisms().size();
  }

  std::size_t number_of_cells() const { return offset[3]; }
  std::size_t id(Cell_type type, std::size_t index) const { return offset[std::size_t(type)] + index; }
  template <int N>
  std::size_t id(std::size_t index) const { return id(cell_type_of(N), index); }
  Cell_type type(std::size_t id) const
  {
    return id < offset[1] ? Cell_type::tetrahedron : (id < offset[2] ? Cell_type::pyramid : Cell_type::prism);
  }
  std::size_t index(std::size_t id) const { return id - offset[std::size_t(type(id))]; }
};

/// The vertices of cell number `id`, whatever its type.
struct Cell_vertices
{
  int size = 0;
  std::array<Vertex_index, 6> vertices;
  Vertex_index operator[](int i) const { return vertices[i]; }
};

template <class Mesh>
Cell_vertices cell_vertices(const Mesh& mesh, const Cell_numbering& numbering, std::size_t id)
{
  Cell_vertices c;
  const std::size_t index = numbering.index(id);
  auto copy = [&](const auto& v) {
    c.size = int(v.size());
    for(int k = 0; k < c.size; ++k)
      c.vertices[k] = v[k];
  };
  switch(numbering.type(id)) {
  case Cell_type::tetrahedron: copy(mesh.tetrahedra()[index].vertices); break;
  case Cell_type::pyramid: copy(mesh.pyramids()[index].vertices); break;
  default: copy(mesh.prisms()[index].vertices); break;
  }
  return c;
}

template <class Array>
void write_vertices(std::ostream& out, const Array& vertices, int n)
{
  out << "(vertices";
  for(int i = 0; i < n; ++i)
    out << ' ' << vertices[i];
  out << ')';
}

/// "prism 7 (vertices 0 1 2 3 4 5)".
template <class Mesh>
std::string describe_cell(const Mesh& mesh, Cell_type type, std::size_t index)
{
  std::ostringstream out;
  out << to_string(type) << ' ' << index << ' ';
  switch(type) {
  case Cell_type::tetrahedron: write_vertices(out, mesh.tetrahedra()[index].vertices, 4); break;
  case Cell_type::pyramid: write_vertices(out, mesh.pyramids()[index].vertices, 5); break;
  default: write_vertices(out, mesh.prisms()[index].vertices, 6); break;
  }
  return out.str();
}

inline const char* boundary_face_name(int number_of_vertices)
{
  return number_of_vertices == 3 ? "boundary triangle" : "boundary quadrilateral";
}

/// "boundary quadrilateral 3 (vertices 4 5 9 8)".
template <class Mesh>
std::string describe_boundary_face(const Mesh& mesh, int number_of_vertices, std::size_t index)
{
  std::ostringstream out;
  out << boundary_face_name(number_of_vertices) << ' ' << index << ' ';
  if(number_of_vertices == 3)
    write_vertices(out, mesh.boundary_triangles()[index].vertices, 3);
  else
    write_vertices(out, mesh.boundary_quadrilaterals()[index].vertices, 4);
  return out.str();
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_MESH_ELEMENTS_H
