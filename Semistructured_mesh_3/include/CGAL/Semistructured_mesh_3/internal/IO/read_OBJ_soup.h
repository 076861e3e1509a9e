// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Wavefront OBJ reader that keeps the groups: each `g NAME` or `o NAME` starts
// a patch (CGAL's OBJ reader skips them, so it cannot be used here). Faces
// before any group go to a patch named after the file. `v/vt/vn` index forms
// and negative (relative) indices are understood; texture and normal data are
// ignored.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_OBJ_SOUP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_OBJ_SOUP_H

#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_line_reader.h>

#include <istream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

template <class Point_3>
void read_OBJ_soup(std::istream& in, const std::string& default_patch, Tagged_triangle_soup<Point_3>& soup)
{
  Text_line_reader reader(in, soup.source);
  Patch_id patch = -1;
  bool any_group = false;
  std::size_t faces = 0;
  std::vector<std::size_t> polygon;
  while(reader.next_significant_line('#')) {
    const auto& tok = reader.tokens();
    const std::string& key = tok[0];
    if(key == "v") {
      if(tok.size() < 4 || tok.size() > 7) // x y z [w] or x y z r g b
        reader.fail("expected 'v x y z'");
      soup.add_point(reader.to_double(tok[1], "x"), reader.to_double(tok[2], "y"), reader.to_double(tok[3], "z"),
                     "vertex " + std::to_string(soup.points.size()) + " (line " +
                       std::to_string(reader.line_number()) + ")");
    } else if(key == "f") {
      if(patch < 0)
        patch = soup.add_patch(default_patch);
      polygon.clear();
      for(std::size_t i = 1; i < tok.size(); ++i) {
        const std::string index = tok[i].substr(0, tok[i].find('/'));
        const long long value = reader.to_integer(index, "a face vertex index");
        // OBJ indices start at 1; negative ones count back from the last vertex read.
        const long long resolved = value > 0 ? value - 1 : (long long)(soup.points.size()) + value;
        if(value == 0 || resolved < 0 || resolved >= (long long)(soup.points.size()))
          reader.fail("face " + std::to_string(faces) + " refers to vertex " + index + " but " +
                      std::to_string(soup.points.size()) + " vertices are defined so far");
        polygon.push_back(std::size_t(resolved));
      }
      soup.add_polygon(polygon, patch, faces, "face " + std::to_string(faces) + " (line " +
                                                std::to_string(reader.line_number()) + ")");
      ++faces;
    } else if(key == "g" || key == "o") {
      std::string name = reader.rest_after_tokens(1);
      if(name.empty())
        name = default_patch;
      patch = soup.add_patch(name);
      any_group = true;
    } else if(key == "vt" || key == "vn" || key == "vp" || key == "usemtl" || key == "mtllib" || key == "s" ||
              key == "l" || key == "p") {
      // texture, normals, materials, smoothing groups, lines, points: not geometry of the surface
    } else {
      reader.fail("unknown OBJ keyword '" + key + "'");
    }
  }
  soup.untagged = !any_group;
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_OBJ_SOUP_H
