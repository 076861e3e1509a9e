// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_medit(): a Hybrid_mesh_3 as a Medit / Gamma Mesh Format file (.mesh).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_MEDIT_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_MEDIT_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Medit_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/write_to_file.h>

#include <ostream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to `os` in the ASCII Medit format (`MeshVersionFormatted 2`,
/// `Dimension 3`, `Vertices`, `Triangles`, `Quadrilaterals`, `Tetrahedra`,
/// `Pyramids`, `Prisms`, `End`; indices 1-based).
///
/// References: a boundary face carries its patch id + 1; a cell carries its
/// layer if it is a boundary-layer cell (1 at the wall), 0 if it is interior
/// and -1 if it is a transition cell. The patch names are listed in comment
/// lines (`# patch <reference> <name>`). Prisms are written in the order of
/// the GMF tools (MMG, Salome), which is VTK's: bottom triangle clockwise seen
/// from the top, i.e. vertices (0,2,1,3,5,4) of the `Hybrid_mesh_3` prism.
/// Tetrahedra and pyramids are copied unchanged (tetrahedron: positive
/// orientation; pyramid: base counterclockwise seen from the apex).
///
/// \throws Input_error if an element uses a missing vertex or patch, a point
/// is not finite, a patch name is empty or holds a control character, or the
/// stream fails.
template <class GT> void write_medit(std::ostream& os, const Hybrid_mesh_3<GT>& mesh)
{
  internal::write_medit(os, mesh);
  internal::check_stream(os, "write_medit", "the output stream");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to the file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or written.
template <class GT> void write_medit(const std::string& filename, const Hybrid_mesh_3<GT>& mesh)
{
  internal::write_to_file(filename, "write_medit", [&](std::ostream& os) { internal::write_medit(os, mesh); });
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_MEDIT_H
