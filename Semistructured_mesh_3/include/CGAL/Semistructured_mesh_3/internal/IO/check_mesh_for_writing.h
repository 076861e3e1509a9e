// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// check_mesh_for_writing: the writers refuse a mesh whose elements point at
// vertices or patches that do not exist, or whose points are not finite,
// before writing a byte: such a file would crash or mislead the next tool.
// (Geometric validity is the checker's job, not the writers'.)

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_CHECK_MESH_FOR_WRITING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_CHECK_MESH_FOR_WRITING_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <cmath>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

template <class GT> void check_mesh_for_writing(const Hybrid_mesh_3<GT>& mesh, const char* writer)
{
  const std::size_t number_of_vertices = mesh.number_of_vertices();
  for(std::size_t v = 0; v < number_of_vertices; ++v) {
    const auto& p = mesh.point(Vertex_index(v));
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw Input_error(std::string(writer) + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  auto check_vertices = [&](const auto& elements, const char* kind) {
    for(std::size_t e = 0; e < elements.size(); ++e)
      for(Vertex_index v : elements[e].vertices)
        if(v >= number_of_vertices)
          throw Input_error(std::string(writer) + ": " + kind + " " + std::to_string(e) + " uses vertex " +
                            std::to_string(v) + " but the mesh has " + std::to_string(number_of_vertices) +
                            " vertices");
  };
  check_vertices(mesh.tetrahedra(), "tetrahedron");
  check_vertices(mesh.pyramids(), "pyramid");
  check_vertices(mesh.prisms(), "prism");
  check_vertices(mesh.boundary_triangles(), "boundary triangle");
  check_vertices(mesh.boundary_quadrilaterals(), "boundary quadrilateral");
  auto check_patches = [&](const auto& faces, const char* kind) {
    for(std::size_t f = 0; f < faces.size(); ++f)
      if(faces[f].patch < 0 || std::size_t(faces[f].patch) >= mesh.number_of_patches())
        throw Input_error(std::string(writer) + ": " + kind + " " + std::to_string(f) + " is on patch " +
                          std::to_string(faces[f].patch) + " but the mesh has " +
                          std::to_string(mesh.number_of_patches()) + " patches");
  };
  check_patches(mesh.boundary_triangles(), "boundary triangle");
  check_patches(mesh.boundary_quadrilaterals(), "boundary quadrilateral");
}

/// Throws an Input_error if a patch name cannot be stored by `writer`: empty,
/// or holding one of `forbidden` (or a control character).
template <class GT>
void check_patch_names(const Hybrid_mesh_3<GT>& mesh, const char* writer, const std::string& forbidden)
{
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p) {
    const std::string& name = mesh.patch_names()[p];
    if(name.empty())
      throw Input_error(std::string(writer) + ": patch " + std::to_string(p) + " has an empty name");
    for(char c : name)
      if(static_cast<unsigned char>(c) < 32 || forbidden.find(c) != std::string::npos)
        throw Input_error(std::string(writer) + ": the name of patch " + std::to_string(p) + " ('" + name +
                          "') holds a character the format cannot store");
  }
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_CHECK_MESH_FOR_WRITING_H
