// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of write_medit(): the ASCII Medit / Gamma Mesh Format (.mesh,
// MeshVersionFormatted 2 = double precision). References: a boundary face
// carries patch id + 1; a cell carries its layer (1 at the wall) if it is a
// boundary-layer cell, 0 if interior, -1 if transition. Patch names, which the
// format cannot hold, are listed in comment lines. Prisms are written in the
// GMF tools' order, which is VTK's (see VTK_prism_vertex_order.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_MEDIT_WRITER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_MEDIT_WRITER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/VTK_prism_vertex_order.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/check_mesh_for_writing.h>

#include <ostream>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

template <int N> int medit_reference(const Cell<N>& cell)
{
  switch(cell.region) {
  case Cell_region::boundary_layer:
    return cell.layer;
  case Cell_region::transition:
    return -1;
  default:
    return 0;
  }
}

template <class GT> void write_medit(std::ostream& os, const Hybrid_mesh_3<GT>& mesh)
{
  check_mesh_for_writing(mesh, "write_medit");
  // A name ends with its comment line.
  check_patch_names(mesh, "write_medit", "");

  Text_writer out(os);
  out << "MeshVersionFormatted 2\n# Semistructured_mesh_3 hybrid mesh\n"
         "# face references: patch id + 1; cell references: layer of a boundary-layer cell (1 at the wall), "
         "0 interior, -1 transition\n";
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
    out << "# patch " << p + 1 << ' ' << mesh.patch_names()[p] << '\n';
  out << "Dimension 3\nVertices\n" << mesh.number_of_vertices() << '\n';
  for(const auto& p : mesh.points())
    out << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << " 0\n";

  auto faces = [&](const char* keyword, const auto& faces) {
    if(faces.empty())
      return;
    out << keyword << '\n' << faces.size() << '\n';
    for(const auto& face : faces) {
      for(Vertex_index v : face.vertices)
        out << v + std::size_t(1) << ' ';
      out << face.patch + 1 << '\n';
    }
  };
  faces("Triangles", mesh.boundary_triangles());
  faces("Quadrilaterals", mesh.boundary_quadrilaterals());

  auto cells = [&](const char* keyword, const auto& cells, const int* order) {
    if(cells.empty())
      return;
    out << keyword << '\n' << cells.size() << '\n';
    for(const auto& cell : cells) {
      for(std::size_t i = 0; i < cell.vertices.size(); ++i)
        out << cell.vertices[order ? std::size_t(order[i]) : i] + std::size_t(1) << ' ';
      out << medit_reference(cell) << '\n';
    }
  };
  cells("Tetrahedra", mesh.tetrahedra(), nullptr);
  cells("Pyramids", mesh.pyramids(), nullptr);
  cells("Prisms", mesh.prisms(), vtk_prism_vertex_order);
  out << "End\n";
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_MEDIT_WRITER_H
