// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_VTU(): a Hybrid_mesh_3 as a VTK XML UnstructuredGrid (.vtu) for ParaView.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_VTU_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_VTU_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/IO/Point_data.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/VTU_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/write_to_file.h>

#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to `os` as a VTK XML UnstructuredGrid, its arrays as text
/// (`VTU_encoding::ascii`, the default) or as little-endian bytes, base64, in
/// an AppendedData block (`VTU_encoding::binary`, `header_type="UInt64"`:
/// smaller for large meshes, and written and read several times faster;
/// ParaView, VTK and meshio read both).
///
/// The grid holds the volume cells (VTK types 10 tetrahedron, 14 pyramid,
/// 13 wedge) followed by the boundary faces as 2D cells (5 triangle, 9 quad),
/// with the cell data arrays `patch` (patch id of a face, -1 on volume cells),
/// `region` (0 boundary layer, 1 transition, 2 interior; -1 on faces),
/// `layer` (-1 on faces) and `dimension` (3 or 2). The patch names are stored
/// as FieldData: one single-value integer array per patch, named after the
/// patch and holding its id. Each entry of `point_data` becomes a PointData
/// array, each entry of `cell_data` a CellData array after the four above. Prisms are reordered to VTK's wedge order (bottom triangle clockwise
/// seen from the top); tetrahedra, pyramids and faces are copied unchanged.
/// Coordinates are printed so that they read back exactly.
///
/// \throws Input_error if an element uses a missing vertex or patch, a point
/// is not finite, a point or cell data array has the wrong size or a
/// non-finite value, or a cell data array takes the name of one written always,
/// or the stream fails.
template <class GT>
void write_VTU(std::ostream& os, const Hybrid_mesh_3<GT>& mesh, const std::vector<Point_data>& point_data = {},
               const std::vector<Cell_data>& cell_data = {}, VTU_encoding encoding = VTU_encoding::ascii)
{
  internal::write_VTU(os, mesh, point_data, cell_data, encoding);
  internal::check_stream(os, "write_VTU", "the output stream");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to the file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or written.
template <class GT>
void write_VTU(const std::string& filename, const Hybrid_mesh_3<GT>& mesh,
               const std::vector<Point_data>& point_data = {}, const std::vector<Cell_data>& cell_data = {},
               VTU_encoding encoding = VTU_encoding::ascii)
{
  internal::write_to_file(filename, "write_VTU",
                          [&](std::ostream& os) { internal::write_VTU(os, mesh, point_data, cell_data, encoding); });
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_VTU_H
