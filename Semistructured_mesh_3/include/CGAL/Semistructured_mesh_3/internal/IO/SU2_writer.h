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

template <class GT>
void write_SU2(std::ostream& os, const Hybrid_mesh_3<GT>& mesh)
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
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' '
        << index++ << '\n';

  std::vector<std::size_t> faces_of_patch(mesh.number_of_patches(), 0);
  for(const auto& f : mesh.boundary_triangles())
    ++faces_of_patch[std::size_t(f.patch)];
  for(const auto& f : mesh.boundary_quadrilaterals())
    ++faces_of_patch[std::size_t(f.patch)];
  std::size_t markers = 0;
  for(std::size_t count : faces_of_patch)
    markers += std::size_t(count > 0);
  out << "NMARK= " << markers << '\n';
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p) {
    if(faces_of_patch[p] == 0)
      continue; // an empty marker is of no use to a solver
    out << "MARKER_TAG= " << mesh.patch_names()[p] << "\nMARKER_ELEMS= " << faces_of_patch[p] << '\n';
    auto faces = [&](const auto& faces, int vtk_type) {
      for(const auto& face : faces) {
        if(std::size_t(face.patch) != p)
          continue;
        out << vtk_type;
        for(Vertex_index v : face.vertices)
          out << ' ' << v;
        out << '\n';
      }
    };
    faces(mesh.boundary_triangles(), 5);
    faces(mesh.boundary_quadrilaterals(), 9);
  }
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_SU2_WRITER_H
