// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// read_gmsh(): a Gmsh .msh volume mesh (MSH 2.2 or 4.1, ASCII or binary) as a Hybrid_mesh_3.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_READ_GMSH_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_READ_GMSH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/File_cursor.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Gmsh_reader.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_whole_stream.h>

#include <fstream>
#include <istream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Reads the Gmsh mesh in `is` into `mesh` (which is cleared first);
/// `source_name` names the input in error messages. `is` must be opened in
/// binary mode if the file may be binary.
///
/// Accepted: MSH 2.0-2.2 and 4.1, ASCII or little-endian binary, written by
/// any tool. Nodes may carry any (unique) tags, in any order, and 4.1
/// parametric coordinates, which are skipped; tags are renumbered into dense
/// vertex indices in file order. Linear elements become:
/// - tetrahedra (type 4): cells of region `interior`;
/// - pyramids (7): cells of region `transition`;
/// - prisms (6): cells of region `boundary_layer`, layer 0 (unknown);
/// - triangles (2) and quadrangles (3): boundary faces, whose patch is the
///   name of their physical surface, `physical_<tag>` if that group has no
///   name, or `surface_<entity tag>` if the face is in no physical group.
///   Named physical surfaces become patches first, in order of tag; then
///   each boundary face that bounds exactly one cell is turned, if needed, to
///   point out of it (combinatorially, from the cell's outward faces).
///
/// Points and lines of any order are skipped; any other element type
/// (hexahedra, second- or higher-order faces and cells, unknown types) is
/// refused. Sections other than $MeshFormat, $PhysicalNames, $Entities,
/// $Nodes and $Elements are skipped.
///
/// \throws Input_error naming the input, the line (and byte offset in binary
/// data), the section and the problem: not a Gmsh file, an unsupported
/// version, a big-endian file, a truncated file, a bad or out-of-range number,
/// a wrong count, a NaN or infinite coordinate, a node tag given twice, an
/// element using a missing node, an unsupported element type, a missing
/// $Nodes or $Elements section.
template <class GT>
void read_gmsh(std::istream& is, Hybrid_mesh_3<GT>& mesh, const std::string& source_name = "<stream>")
{
  std::string data = internal::read_whole_stream(is);
  if(is.bad())
    throw Input_error(source_name + ": read error");
  if(data.empty())
    throw Input_error(source_name + ": empty file");
  mesh.clear();
  internal::File_cursor cursor(std::move(data), source_name);
  internal::Gmsh_reader<GT> reader(cursor, mesh);
  reader.read();
}

/// \ingroup PkgSemistructuredMesh3IO
/// Reads the Gmsh mesh file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or is malformed.
template <class GT = Exact_predicates_inexact_constructions_kernel>
Hybrid_mesh_3<GT> read_gmsh(const std::string& filename)
{
  std::ifstream is(filename, std::ios::in | std::ios::binary);
  if(!is)
    throw Input_error("read_gmsh: cannot open '" + filename + "'");
  Hybrid_mesh_3<GT> mesh;
  read_gmsh(is, mesh, filename);
  return mesh;
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_READ_GMSH_H
