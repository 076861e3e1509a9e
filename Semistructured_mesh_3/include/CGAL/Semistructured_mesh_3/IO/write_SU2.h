// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_SU2(): a Hybrid_mesh_3 as an SU2 native mesh (.su2).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_SU2_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_SU2_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/SU2_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/write_to_file.h>

#include <ostream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to `os` in SU2's native ASCII format: `NDIME= 3`, `NELEM=`
/// with the cells as VTK type ids (10, 14, 13) and VTK vertex orders (prisms
/// reordered as in `write_VTU()`), `NPOIN=` with 0-based indices, and
/// `NMARK=` with one `MARKER_TAG=` per patch that has faces (patches without
/// faces are left out), its faces as VTK 5 (triangle) and 9 (quadrilateral).
///
/// \throws Input_error if an element uses a missing vertex or patch, a point
/// is not finite, a patch name is empty or holds a blank, `=`, `,`, a
/// parenthesis or a control character (SU2 could not match it in its
/// configuration file), or the stream fails.
template <class GT> void write_SU2(std::ostream& os, const Hybrid_mesh_3<GT>& mesh)
{
  internal::write_SU2(os, mesh);
  internal::check_stream(os, "write_SU2", "the output stream");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to the file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or written.
template <class GT> void write_SU2(const std::string& filename, const Hybrid_mesh_3<GT>& mesh)
{
  internal::write_to_file(filename, "write_SU2", [&](std::ostream& os) { internal::write_SU2(os, mesh); });
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_SU2_H
