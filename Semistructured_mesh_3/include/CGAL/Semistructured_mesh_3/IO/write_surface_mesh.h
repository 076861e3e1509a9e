// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_surface_mesh(): a classified surface mesh in the format its file
// extension names: .vtp (VTK PolyData with the classification), .stl
// (multi-solid ASCII, one solid per patch), .msh (Gmsh 4.1, one physical
// surface per patch).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_SURFACE_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_SURFACE_MESH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/write_VTP.h>
#include <CGAL/Semistructured_mesh_3/IO/write_gmsh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_tagged_stl.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// The triangles and patches of `surface` as a `Tagged_surface_mesh` (the classification is dropped).
template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> to_tagged_surface_mesh(const Classified_surface_mesh<GeomTraits>& surface)
{
  Tagged_surface_mesh<GeomTraits> tagged;
  tagged.patch_names() = surface.patch_names();
  const auto& mesh = surface.mesh();
  std::vector<typename Tagged_surface_mesh<GeomTraits>::vertex_descriptor> vertex_of(mesh.number_of_vertices() +
                                                                                    mesh.number_of_removed_vertices());
  for(auto v : mesh.vertices())
    vertex_of[std::size_t(v)] = tagged.add_vertex(mesh.point(v));
  for(auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    tagged.add_face(vertex_of[std::size_t(mesh.source(h))], vertex_of[std::size_t(mesh.target(h))],
                    vertex_of[std::size_t(mesh.target(mesh.next(h)))], surface.patch(f));
  }
  return tagged;
}

/// \ingroup PkgSemistructuredMesh3IO
/// The triangles of `surface` as the boundary triangles of a `Hybrid_mesh_3` without cells.
template <class GeomTraits>
Hybrid_mesh_3<GeomTraits> to_boundary_mesh(const Classified_surface_mesh<GeomTraits>& surface)
{
  Hybrid_mesh_3<GeomTraits> boundary;
  boundary.patch_names() = surface.patch_names();
  const auto& mesh = surface.mesh();
  std::vector<Vertex_index> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for(auto v : mesh.vertices())
    index[std::size_t(v)] = boundary.add_vertex(mesh.point(v));
  for(auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    boundary.add_boundary_triangle(index[std::size_t(mesh.source(h))], index[std::size_t(mesh.target(h))],
                                   index[std::size_t(mesh.target(mesh.next(h)))], surface.patch(f));
  }
  return boundary;
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `surface` to `filename` in the format of its extension (`.vtp`,
/// `.stl`, `.msh`, case-insensitive).
/// \throws Input_error for another extension or a file that cannot be written.
template <class GeomTraits>
void write_surface_mesh(const std::string& filename, const Classified_surface_mesh<GeomTraits>& surface)
{
  const std::size_t dot = filename.find_last_of('.');
  std::string extension = dot == std::string::npos ? std::string() : filename.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if(extension == "vtp")
    write_VTP(filename, surface);
  else if(extension == "stl")
    write_tagged_stl(filename, to_tagged_surface_mesh(surface));
  else if(extension == "msh")
    write_gmsh(filename, to_boundary_mesh(surface));
  else
    throw Input_error(filename + ": unknown surface mesh format '." + extension + "' (expected .vtp, .stl or .msh)");
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_SURFACE_MESH_H
