// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OFF reader (also COFF, NOFF, CNOFF: the extra per-vertex and per-face data
// after the coordinates and indices is skipped). OFF carries no patches: the
// surface is one patch named after the file, or is split at sharp edges later.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_OFF_SOUP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_OFF_SOUP_H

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
void read_OFF_soup(std::istream& in, const std::string& default_patch, Tagged_triangle_soup<Point_3>& soup)
{
  Text_line_reader reader(in, soup.source);
  soup.untagged = true;
  if(!reader.next_significant_line('#'))
    throw Input_error(soup.source + ": the file is empty");
  std::vector<std::string> header = reader.tokens();
  const std::string keyword = header[0];
  if(keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF")
    reader.fail("expected the OFF header ('OFF', 'COFF', 'NOFF' or 'CNOFF'), found '" + keyword + "'");
  header.erase(header.begin());
  if(header.empty()) { // the counts are on the next line
    if(!reader.next_significant_line('#'))
      reader.fail("the file ends before the vertex and face counts");
    header = reader.tokens();
  }
  if(header.size() < 2)
    reader.fail("expected 'number_of_vertices number_of_faces [number_of_edges]'");
  const long long number_of_vertices = reader.to_integer(header[0], "the vertex count");
  const long long number_of_faces = reader.to_integer(header[1], "the face count");
  if(number_of_vertices < 0 || number_of_faces < 0)
    reader.fail("negative vertex or face count");
  for(long long v = 0; v < number_of_vertices; ++v) {
    if(!reader.next_significant_line('#'))
      reader.fail("the file ends after " + std::to_string(v) + " of " + std::to_string(number_of_vertices) +
                  " vertices");
    const auto& tok = reader.tokens();
    if(tok.size() < 3)
      reader.fail("vertex " + std::to_string(v) + ": expected 'x y z'");
    soup.add_point(reader.to_double(tok[0], "x"), reader.to_double(tok[1], "y"), reader.to_double(tok[2], "z"),
                   "vertex " + std::to_string(v) + " (line " + std::to_string(reader.line_number()) + ")");
  }
  const Patch_id patch = soup.add_patch(default_patch);
  std::vector<std::size_t> polygon;
  for(long long f = 0; f < number_of_faces; ++f) {
    if(!reader.next_significant_line('#'))
      reader.fail("the file ends after " + std::to_string(f) + " of " + std::to_string(number_of_faces) + " faces");
    const auto& tok = reader.tokens();
    const long long n = reader.to_integer(tok[0], "the number of vertices of a face");
    if(n < 0 || (long long)(tok.size()) < n + 1)
      reader.fail("face " + std::to_string(f) + " announces " + tok[0] + " vertices but lists " +
                  std::to_string(tok.size() - 1));
    polygon.clear();
    for(long long i = 1; i <= n; ++i) {
      const long long index = reader.to_integer(tok[std::size_t(i)], "a face vertex index");
      if(index < 0 || index >= number_of_vertices)
        reader.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(index) + " of " +
                    std::to_string(number_of_vertices));
      polygon.push_back(std::size_t(index));
    }
    soup.add_polygon(polygon, patch, std::size_t(f),
                     "face " + std::to_string(f) + " (line " + std::to_string(reader.line_number()) + ")");
  }
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_OFF_SOUP_H
