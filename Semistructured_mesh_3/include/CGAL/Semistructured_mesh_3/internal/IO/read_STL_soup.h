// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// STL reader: ASCII with several `solid NAME ... endsolid` blocks (one patch
// per solid, as OpenFOAM users write them), and binary STL (one patch).
// Vertices are repeated per facet in STL; they are merged later by exact
// coordinates, in validation.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_STL_SOUP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_STL_SOUP_H

#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_line_reader.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_whole_stream.h>

#include <cstdint>
#include <cstring>
#include <istream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

inline float read_little_endian_float(const unsigned char* bytes)
{
  const std::uint32_t bits = std::uint32_t(bytes[0]) | (std::uint32_t(bytes[1]) << 8) |
                             (std::uint32_t(bytes[2]) << 16) | (std::uint32_t(bytes[3]) << 24);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

template <class Point_3>
void read_binary_STL_soup(const std::string& content, const std::string& default_patch,
                          Tagged_triangle_soup<Point_3>& soup)
{
  const auto* bytes = reinterpret_cast<const unsigned char*>(content.data());
  const std::uint32_t count = std::uint32_t(bytes[80]) | (std::uint32_t(bytes[81]) << 8) |
                              (std::uint32_t(bytes[82]) << 16) | (std::uint32_t(bytes[83]) << 24);
  soup.untagged = true;
  const Patch_id patch = soup.add_patch(default_patch);
  for(std::uint32_t t = 0; t < count; ++t) {
    const unsigned char* facet = bytes + 84 + 50 * std::size_t(t) + 12; // skip the normal: recomputed from vertices
    std::vector<std::size_t> vertices;
    for(int k = 0; k < 3; ++k) {
      const unsigned char* v = facet + 12 * k;
      vertices.push_back(soup.add_point(read_little_endian_float(v), read_little_endian_float(v + 4),
                                        read_little_endian_float(v + 8),
                                        "facet " + std::to_string(t) + " vertex " + std::to_string(k)));
    }
    soup.add_polygon(vertices, patch, t, "facet " + std::to_string(t));
  }
}

template <class Point_3>
void read_ASCII_STL_soup(std::istream& in, const std::string& default_patch, Tagged_triangle_soup<Point_3>& soup)
{
  Text_line_reader reader(in, soup.source);
  Patch_id patch = -1;         // inside a solid when >= 0
  int vertices_in_facet = -1;  // -1 outside a facet
  bool in_loop = false;
  std::vector<std::size_t> facet;
  std::size_t facets = 0, solids = 0;
  while(reader.next_significant_line('\0')) {
    const auto& tok = reader.tokens();
    const std::string& key = tok[0];
    if(key == "solid") {
      if(patch >= 0)
        reader.fail("'solid' inside solid '" + soup.patch_name(patch) + "' (missing 'endsolid')");
      std::string name = reader.rest_after_tokens(1);
      if(name.empty())
        name = solids == 0 ? default_patch : default_patch + "_" + std::to_string(solids);
      patch = soup.add_patch(name);
      ++solids;
    } else if(key == "endsolid") {
      if(patch < 0 || vertices_in_facet >= 0)
        reader.fail("'endsolid' without an open solid or inside a facet");
      patch = -1;
    } else if(key == "facet") {
      if(patch < 0)
        reader.fail("'facet' outside a solid");
      if(vertices_in_facet >= 0)
        reader.fail("'facet' inside a facet (missing 'endfacet')");
      if(tok.size() != 5 || tok[1] != "normal")
        reader.fail("expected 'facet normal nx ny nz'");
      for(int k = 2; k < 5; ++k)
        reader.to_double(tok[k], "a facet normal component");
      vertices_in_facet = 0;
      facet.clear();
    } else if(key == "outer") {
      if(vertices_in_facet != 0 || in_loop || tok.size() != 2 || tok[1] != "loop")
        reader.fail("expected 'outer loop' right after 'facet normal'");
      in_loop = true;
    } else if(key == "vertex") {
      if(!in_loop)
        reader.fail("'vertex' outside 'outer loop'");
      if(tok.size() != 4)
        reader.fail("expected 'vertex x y z'");
      facet.push_back(soup.add_point(reader.to_double(tok[1], "x"), reader.to_double(tok[2], "y"),
                                     reader.to_double(tok[3], "z"),
                                     "line " + std::to_string(reader.line_number()) + " (vertex of facet " +
                                       std::to_string(facets) + ")"));
      ++vertices_in_facet;
    } else if(key == "endloop") {
      if(!in_loop)
        reader.fail("'endloop' without 'outer loop'");
      in_loop = false;
    } else if(key == "endfacet") {
      if(vertices_in_facet < 0 || in_loop)
        reader.fail("'endfacet' without an open facet or inside its loop");
      if(vertices_in_facet != 3)
        reader.fail("facet " + std::to_string(facets) + " has " + std::to_string(vertices_in_facet) +
                    " vertices; STL facets are triangles");
      soup.add_polygon(facet, patch, facets, "facet " + std::to_string(facets));
      ++facets;
      vertices_in_facet = -1;
    } else {
      reader.fail("unexpected '" + key + "' in an ASCII STL file");
    }
  }
  if(patch >= 0 || vertices_in_facet >= 0)
    throw Input_error(soup.source + ": the file ends inside " +
                      (vertices_in_facet >= 0 ? std::string("a facet") : "solid '" + soup.patch_name(patch) + "'") +
                      " (truncated file?)");
  if(solids == 0)
    throw Input_error(soup.source + ": no 'solid' in the file");
}

/// Reads an STL file (binary or ASCII, told apart by size: a binary file of n
/// facets has exactly 84 + 50 n bytes, even when its header starts with "solid").
template <class Point_3>
void read_STL_soup(std::istream& in, const std::string& default_patch, Tagged_triangle_soup<Point_3>& soup)
{
  const std::string content = read_whole_stream(in);
  if(content.size() >= 84) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(content.data());
    const std::uint64_t count = std::uint32_t(bytes[80]) | (std::uint32_t(bytes[81]) << 8) |
                                (std::uint32_t(bytes[82]) << 16) | (std::uint32_t(bytes[83]) << 24);
    if(content.size() == 84 + 50 * count) {
      read_binary_STL_soup(content, default_patch, soup);
      return;
    }
  }
  std::size_t first = content.find_first_not_of(" \t\r\n");
  if(first == std::string::npos)
    throw Input_error(soup.source + ": the file is empty");
  if(content.compare(first, 5, "solid") != 0)
    throw Input_error(soup.source + ": neither ASCII STL (it does not start with 'solid') nor binary STL (" +
                      std::to_string(content.size()) + " bytes is not 84 + 50 x the facet count of its header)");
  std::istringstream text(content);
  read_ASCII_STL_soup(text, default_patch, soup);
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_STL_SOUP_H
