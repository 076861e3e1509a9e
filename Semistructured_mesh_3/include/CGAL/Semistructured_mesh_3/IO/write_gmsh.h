// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_gmsh(): a Hybrid_mesh_3 as a Gmsh .msh file (MSH 4.1 or 2.2, ASCII).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_GMSH_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_GMSH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Gmsh_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/write_to_file.h>

#include <ostream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// The versions of the Gmsh MSH format `write_gmsh()` can write.
enum class Gmsh_version {
  v4_1, ///< MSH 4.1, Gmsh's current format
  v2_2  ///< MSH 2.2, the legacy format many converters still expect
};

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to `os` in the Gmsh MSH format `version` (ASCII).
///
/// Every patch becomes a physical surface named after it, with physical tag
/// patch id + 1 (and, in 4.1, a surface entity with the same tag); all cells
/// form the physical volume `"fluid"`, with tag `mesh.number_of_patches() + 1`.
/// So `gmshToFoam` yields one named OpenFOAM patch per patch. Element types:
/// 2 triangle, 3 quadrangle, 4 tetrahedron, 6 prism, 7 pyramid; vertex orders
/// are Gmsh's and are copied unchanged. Node tags are vertex index + 1.
/// Coordinates are printed so that they read back exactly. Cell regions and
/// layers are not stored (the format has no place for them).
///
/// \throws Input_error if an element uses a missing vertex or patch, a point
/// is not finite, a patch name is empty or holds a double quote or a control
/// character, or the stream fails.
template <class GT>
void write_gmsh(std::ostream& os, const Hybrid_mesh_3<GT>& mesh, Gmsh_version version = Gmsh_version::v4_1)
{
  {
    internal::Gmsh_writer<GT> writer(os, mesh);
    if(version == Gmsh_version::v2_2)
      writer.write_2_2();
    else
      writer.write_4_1();
  }
  internal::check_stream(os, "write_gmsh", "the output stream");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to the file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or written.
template <class GT>
void write_gmsh(const std::string& filename, const Hybrid_mesh_3<GT>& mesh, Gmsh_version version = Gmsh_version::v4_1)
{
  internal::write_to_file(filename, "write_gmsh", [&](std::ostream& os) { write_gmsh(os, mesh, version); });
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_GMSH_H
