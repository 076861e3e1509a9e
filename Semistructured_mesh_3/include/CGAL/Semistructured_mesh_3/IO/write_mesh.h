// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_mesh(): writes a Hybrid_mesh_3 in the format its file name's extension names.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_MESH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/Point_data.h>
#include <CGAL/Semistructured_mesh_3/IO/write_OpenFOAM.h>
#include <CGAL/Semistructured_mesh_3/IO/write_SU2.h>
#include <CGAL/Semistructured_mesh_3/IO/write_VTU.h>
#include <CGAL/Semistructured_mesh_3/IO/write_gmsh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_medit.h>
#ifdef CGAL_SSM3_USE_CGNS
#include <CGAL/Semistructured_mesh_3/IO/write_CGNS.h>
#endif

#include <cctype>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Options of `write_mesh()`.
struct Write_options
{
  /// The MSH version of a `.msh` file.
  Gmsh_version gmsh_version = Gmsh_version::v4_1;
  /// Per-vertex arrays stored in a `.vtu` file (ignored by the other formats).
  std::vector<Point_data> point_data;
  /// Patches written as walls in an OpenFOAM polyMesh (see `OpenFOAM_options`).
  std::vector<std::string> openfoam_wall_patches;
  /// How a `.vtu` file stores its arrays; unset: binary (zlib-compressed where the
  /// build has zlib) for a mesh of more than `vtu_binary_above` cells and boundary
  /// faces, ASCII (readable) for smaller ones.
  std::optional<VTU_encoding> vtu_encoding;
  std::size_t vtu_binary_above = 200000;
};

/// \ingroup PkgSemistructuredMesh3IO
/// The extensions `write_mesh()` knows, for messages: `".vtu .msh .su2 .mesh .cgns"` (`.cgns` where the
/// program is built with the CGNS library: `CGAL_SSM3_USE_CGNS` defined).
inline const char* supported_mesh_extensions()
{
#ifdef CGAL_SSM3_USE_CGNS
  return ".vtu .msh .su2 .mesh .cgns";
#else
  return ".vtu .msh .su2 .mesh";
#endif
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to `filename` in the format its extension names (case
/// ignored): `.vtu` `write_VTU()` (binary above `options.vtu_binary_above`
/// elements, zlib-compressed where the build has zlib, unless `options.vtu_encoding` says), `.msh` `write_gmsh()` (version
/// `options.gmsh_version`, 4.1 by default), `.su2` `write_SU2()`, `.mesh`
/// `write_medit()`, `.cgns` `write_CGNS()` (where built with the CGNS
/// library, `CGAL_SSM3_USE_CGNS`; else an Input_error says so). A name with no extension, ending in `/` or naming a
/// `polyMesh` folder is a folder: `write_OpenFOAM()` (walls
/// `options.openfoam_wall_patches`).
///
/// \throws Input_error naming the extension and the supported ones if the
/// extension is unknown, and the errors of the writer it calls.
template <class GT>
void write_mesh(const std::string& filename, const Hybrid_mesh_3<GT>& mesh,
                const Write_options& options = Write_options())
{
  const std::size_t dot = filename.find_last_of('.');
  const std::size_t slash = filename.find_last_of("/\\");
  std::string extension;
  if(dot != std::string::npos && (slash == std::string::npos || dot > slash))
    extension = filename.substr(dot);
  std::string lower = extension;
  for(char& c : lower)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool folder = extension.empty() || filename.back() == '/' || filename.back() == '\\' ||
                      (slash == std::string::npos ? filename : filename.substr(slash + 1)) == "polyMesh";
  if(folder)
    write_OpenFOAM(filename, mesh, OpenFOAM_options{options.openfoam_wall_patches});
  else if(lower == ".vtu") {
    const std::size_t elements = mesh.number_of_cells() + mesh.number_of_boundary_faces();
    const VTU_encoding encoding =
      options.vtu_encoding ? *options.vtu_encoding
                           : (elements <= options.vtu_binary_above ? VTU_encoding::ascii
                              : vtu_compression_support()         ? VTU_encoding::compressed
                                                                  : VTU_encoding::binary);
    write_VTU(filename, mesh, options.point_data, {}, encoding);
  }
  else if(lower == ".msh")
    write_gmsh(filename, mesh, options.gmsh_version);
  else if(lower == ".su2")
    write_SU2(filename, mesh);
  else if(lower == ".mesh")
    write_medit(filename, mesh);
  else if(lower == ".cgns")
#ifdef CGAL_SSM3_USE_CGNS
    write_CGNS(filename, mesh);
#else
    throw Input_error("write_mesh: '" + filename + "': this program was built without the CGNS library "
                      "(Debian: libcgns-dev), so it cannot write .cgns; supported: " +
                      std::string(supported_mesh_extensions()));
#endif
  else
    throw Input_error("write_mesh: '" + filename + "': unknown extension '" + extension +
                      "'; supported: " + supported_mesh_extensions() + ", or a folder for OpenFOAM");
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_MESH_H
