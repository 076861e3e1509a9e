// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Readers of tagged surfaces (triangulated CAD whose faces carry patch names):
// STL (multi-solid ASCII, binary), OBJ (g/o groups), PLY (face patch
// property), OFF (one patch, or split at sharp edges), Gmsh .msh (physical
// surfaces), dispatched by file extension. Every surface read is validated (internal/validate_tagged_surface.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_READ_TAGGED_SURFACE_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_READ_TAGGED_SURFACE_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_MSH_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_OBJ_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_OFF_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_PLY_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_STL_soup.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/validate_tagged_surface.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <istream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// The surface formats `read_tagged_surface()` understands.
enum class Surface_format { STL, OBJ, PLY, OFF, MSH };

/// \ingroup PkgSemistructuredMesh3IO
/// The format of `filename` from its extension (case-insensitive): `.stl`,
/// `.obj`, `.ply`, `.off`, `.msh`. Throws `Input_error` for any other extension.
inline Surface_format surface_format_from_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  std::string extension = dot == std::string::npos ? std::string() : filename.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if(extension == "stl") return Surface_format::STL;
  if(extension == "obj") return Surface_format::OBJ;
  if(extension == "ply") return Surface_format::PLY;
  if(extension == "off") return Surface_format::OFF;
  if(extension == "msh") return Surface_format::MSH;
  throw Input_error(filename + ": unknown surface format '." + extension +
                    "' (expected .stl, .obj, .ply, .off or .msh)");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Reads a tagged surface from `in` in `format`; `source` names it in messages
/// and gives the name of the patch of untagged input (its file name without
/// folder and extension).
///
/// The surface is validated against `requirements`: degenerate triangles,
/// non-manifold edges or vertices, an open surface (when it must be closed),
/// self-intersections and non-orientable surfaces are refused with an
/// `Input_error` naming the triangles (index in the file) and patches at
/// fault; duplicate points are merged and an inconsistent orientation is
/// repaired (see `Tagged_surface_requirements`), the repairs being reported
/// in `repairs` when not null. The result has its faces oriented out of the
/// domain the surface bounds.
template <class K = Exact_predicates_inexact_constructions_kernel>
Tagged_surface_mesh<K> read_tagged_surface(std::istream& in, Surface_format format, const std::string& source,
                                           const Tagged_surface_requirements& requirements = {},
                                           Tagged_surface_repairs* repairs = nullptr)
{
  Semistructured_mesh_3::IO::internal::Tagged_triangle_soup<typename K::Point_3> soup;
  soup.source = source;
  std::string stem = source.substr(source.find_last_of("/\\") == std::string::npos ? 0
                                                                                   : source.find_last_of("/\\") + 1);
  stem = stem.substr(0, stem.find_last_of('.'));
  if(stem.empty())
    stem = "surface";
  switch(format) {
  case Surface_format::STL: Semistructured_mesh_3::IO::internal::read_STL_soup(in, stem, soup); break;
  case Surface_format::OBJ: Semistructured_mesh_3::IO::internal::read_OBJ_soup(in, stem, soup); break;
  case Surface_format::PLY: Semistructured_mesh_3::IO::internal::read_PLY_soup(in, stem, soup); break;
  case Surface_format::OFF: Semistructured_mesh_3::IO::internal::read_OFF_soup(in, stem, soup); break;
  case Surface_format::MSH: Semistructured_mesh_3::IO::internal::read_MSH_soup<K>(in, soup); break;
  }
  return Semistructured_mesh_3::IO::internal::make_validated_tagged_surface<K>(soup, requirements, repairs);
}

/// \ingroup PkgSemistructuredMesh3IO
/// Reads the tagged surface file `filename`, its format told by its extension
/// (see `read_tagged_surface(std::istream&, ...)`). Throws `Input_error` if the
/// file cannot be opened.
template <class K = Exact_predicates_inexact_constructions_kernel>
Tagged_surface_mesh<K> read_tagged_surface(const std::string& filename,
                                           const Tagged_surface_requirements& requirements = {},
                                           Tagged_surface_repairs* repairs = nullptr)
{
  const Surface_format format = surface_format_from_extension(filename);
  std::ifstream in(filename, std::ios::binary);
  if(!in)
    throw Input_error(filename + ": cannot open the file");
  return read_tagged_surface<K>(in, format, filename, requirements, repairs);
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_READ_TAGGED_SURFACE_H
