// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tagged_triangle_soup: what every surface reader produces before validation:
// points, triangles with a patch each, and where each triangle came from in
// the file, so that a refusal can name the face at fault.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TAGGED_TRIANGLE_SOUP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TAGGED_TRIANGLE_SOUP_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

template <class Point_3>
struct Tagged_triangle_soup
{
  /// Name of the source, used in every message ("wing.stl").
  std::string source;
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<Patch_id> triangle_patches;
  /// Index of the face of the file each triangle comes from (polygons are split in fans).
  std::vector<std::size_t> triangle_source_faces;
  std::vector<std::string> patch_names;
  /// True when the file carries no patch information (OFF, untagged PLY/OBJ, binary STL).
  bool untagged = false;
  /// What the source faces are where they are not the file's polygons ("CAD face" for a
  /// tessellated CAD file): then every message names the triangle's source face so.
  std::string source_face_kind;

  Patch_id add_patch(const std::string& name)
  {
    for(std::size_t i = 0; i < patch_names.size(); ++i)
      if(patch_names[i] == name)
        return Patch_id(i);
    patch_names.push_back(name);
    return Patch_id(patch_names.size() - 1);
  }

  std::size_t add_point(double x, double y, double z, const std::string& where)
  {
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Input_error(source + ": " + where + " has a non-finite coordinate (" + std::to_string(x) + ", " +
                        std::to_string(y) + ", " + std::to_string(z) + ")");
    points.emplace_back(x, y, z);
    return points.size() - 1;
  }

  /// Adds a polygon of the file (a fan of triangles from its first vertex).
  void add_polygon(const std::vector<std::size_t>& vertices, Patch_id patch, std::size_t source_face,
                   const std::string& where)
  {
    if(vertices.size() < 3)
      throw Input_error(source + ": " + where + " has " + std::to_string(vertices.size()) +
                        " vertices; a face needs at least 3");
    for(std::size_t v : vertices)
      if(v >= points.size())
        throw Input_error(source + ": " + where + " refers to vertex " + std::to_string(v) + " but there are only " +
                          std::to_string(points.size()) + " vertices");
    for(std::size_t i = 1; i + 1 < vertices.size(); ++i) {
      triangles.push_back({vertices[0], vertices[i], vertices[i + 1]});
      triangle_patches.push_back(patch);
      triangle_source_faces.push_back(source_face);
    }
  }

  std::string patch_name(Patch_id p) const
  {
    return p >= 0 && std::size_t(p) < patch_names.size() ? patch_names[std::size_t(p)] : std::to_string(p);
  }

  /// "triangle 12 (face 10 of the file, patch 'inlet')", for messages.
  std::string describe_triangle(std::size_t t) const
  {
    std::string s = "triangle " + std::to_string(t);
    if(!source_face_kind.empty() && t < triangle_source_faces.size())
      s += " (" + source_face_kind + " " + std::to_string(triangle_source_faces[t]);
    else if(t < triangle_source_faces.size() && triangle_source_faces[t] != t)
      s += " (face " + std::to_string(triangle_source_faces[t]) + " of the file";
    else
      s += " (";
    if(s.back() != '(')
      s += ", ";
    s += "patch '" + patch_name(triangle_patches[t]) + "')";
    return s;
  }
};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TAGGED_TRIANGLE_SOUP_H
