// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of write_SU2(): SU2's native ASCII mesh. Elements carry VTK type
// ids and VTK's vertex order (prisms reordered, see VTK_prism_vertex_order.h);
// indices are 0-based; each non-empty patch is a marker.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_SU2_WRITER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_SU2_WRITER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/VTK_prism_vertex_order.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/check_mesh_for_writing.h>

#include <ostream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

template <class GT> void write_SU2(std::ostream& os, const Hybrid_mesh_3<GT>& mesh)
{
  check_mesh_for_writing(mesh, "write_SU2");
  // SU2 reads "MARKER_TAG= name" up to the end of the line and matches it
  // against the names of its configuration file, where blanks separate items.
  check_patch_names(mesh, "write_SU2", " \t=,()");

  Text_writer out(os);
  out << "% Semistructured_mesh_3 hybrid mesh\nNDIME= 3\nNELEM= " << mesh.number_of_cells() << '\n';
  std::size_t index = 0;
  auto cells = [&](const auto& cells, int vtk_type, const int* order) {
    for(const auto& cell : cells) {
      out << vtk_type;
      for(std::size_t i = 0; i < cell.vertices.size(); ++i)
        out << ' ' << cell.vertices[order ? std::size_t(order[i]) : i];
      out << ' ' << index++ << '\n';
    }
  };
  cells(mesh.tetrahedra(), 10, nullptr);
  cells(mesh.pyramids(), 14, nullptr);
  cells(mesh.prisms(), 13, vtk_prism_vertex_order);

  out << "NPOIN= " << mesh.number_of_vertices() << '\n';
  index = 0;
  for(const auto& p : mesh.points())
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' ' << index++
        << '\n';

  // The faces of each patch, triangles first.
  std::vector<std::vector<std::size_t>> triangles_of(mesh.number_of_patches()),
      quadrilaterals_of(mesh.number_of_patches());
  for(std::size_t f = 0; f < mesh.boundary_triangles().size(); ++f)
    triangles_of[std::size_t(mesh.boundary_triangles()[f].patch)].push_back(f);
  for(std::size_t f = 0; f < mesh.boundary_quadrilaterals().size(); ++f)
    quadrilaterals_of[std::size_t(mesh.boundary_quadrilaterals()[f].patch)].push_back(f);
  std::size_t markers = 0;
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
    markers += std::size_t(!triangles_of[p].empty() || !quadrilaterals_of[p].empty());
  out << "NMARK= " << markers << '\n';
  auto faces = [&](const auto& faces, const std::vector<std::size_t>& which, int vtk_type) {
    for(std::size_t f : which) {
      out << vtk_type;
      for(Vertex_index v : faces[f].vertices)
        out << ' ' << v;
      out << '\n';
    }
  };
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p) {
    const std::size_t count = triangles_of[p].size() + quadrilaterals_of[p].size();
    if(count == 0)
      continue; // an empty marker is of no use to a solver
    out << "MARKER_TAG= " << mesh.patch_names()[p] << "\nMARKER_ELEMS= " << count << '\n';
    faces(mesh.boundary_triangles(), triangles_of[p], 5);
    faces(mesh.boundary_quadrilaterals(), quadrilaterals_of[p], 9);
  }
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_SU2_WRITER_H
