// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing a tagged surface as a multi-solid ASCII STL file: one `solid NAME`
// block per patch, the way OpenFOAM's snappyHexMesh and surface tools read
// named regions. Coordinates are written with 17 significant digits, so
// reading the file back gives the same doubles.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_TAGGED_STL_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_TAGGED_STL_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `surface` to `out` as ASCII STL with one solid per patch, named as
/// the patch and in patch-id order; a patch without faces is written as an
/// empty solid, so the patch list survives a round trip. Facet normals are
/// the unit normals of the triangles (right-hand rule).
/// \throws Input_error if a patch name is empty or contains white space (an
///         STL solid name is one word), or if the stream fails.
template <class GeomTraits>
void write_tagged_stl(std::ostream& out, const Tagged_surface_mesh<GeomTraits>& surface)
{
  const auto& mesh = surface.mesh();
  const auto& names = surface.patch_names();
  for(const std::string& name : names)
    if(name.empty() || name.find_first_of(" \t\r\n") != std::string::npos)
      throw Input_error("write_tagged_stl: patch name '" + name + "' is not a single word");
  std::vector<std::vector<typename Tagged_surface_mesh<GeomTraits>::face_descriptor>> faces_of(names.size());
  for(auto f : faces(mesh)) {
    const Patch_id p = surface.patch(f);
    if(p < 0 || std::size_t(p) >= names.size())
      throw Input_error("write_tagged_stl: face " + std::to_string(std::size_t(f)) + " has patch id " +
                        std::to_string(p) + ", which has no name");
    faces_of[p].push_back(f);
  }
  const auto precision = out.precision(17);
  for(std::size_t p = 0; p < names.size(); ++p) {
    out << "solid " << names[p] << "\n";
    for(auto f : faces_of[p]) {
      const auto h = halfedge(f, mesh);
      const auto& a = mesh.point(source(h, mesh));
      const auto& b = mesh.point(target(h, mesh));
      const auto& c = mesh.point(target(next(h, mesh), mesh));
      const auto n = CGAL::cross_product(b - a, c - a);
      const double length = std::sqrt(CGAL::to_double(n.squared_length()));
      const double scale = length > 0 ? 1 / length : 0;
      out << "  facet normal " << CGAL::to_double(n.x()) * scale << " " << CGAL::to_double(n.y()) * scale << " "
          << CGAL::to_double(n.z()) * scale << "\n    outer loop\n";
      for(const auto* q : {&a, &b, &c})
        out << "      vertex " << CGAL::to_double(q->x()) << " " << CGAL::to_double(q->y()) << " "
            << CGAL::to_double(q->z()) << "\n";
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << names[p] << "\n";
  }
  out.precision(precision);
  if(!out)
    throw Input_error("write_tagged_stl: could not write the STL stream");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `surface` to the file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or written.
template <class GeomTraits>
void write_tagged_stl(const std::string& filename, const Tagged_surface_mesh<GeomTraits>& surface)
{
  std::ofstream out(filename);
  if(!out)
    throw Input_error("write_tagged_stl: cannot open '" + filename + "' for writing");
  write_tagged_stl(out, surface);
  out.close();
  if(!out)
    throw Input_error("write_tagged_stl: could not write '" + filename + "'");
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_TAGGED_STL_H
