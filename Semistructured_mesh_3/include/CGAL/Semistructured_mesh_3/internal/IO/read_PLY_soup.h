// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// PLY reader (ascii, binary_little_endian, binary_big_endian). The patch of a
// face is the face property `patch` or `patch_id` (any integer type); its
// name comes from a header comment `comment patch ID NAME` when there is one,
// "patch_ID" otherwise. Other elements and properties are skipped.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_PLY_SOUP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_PLY_SOUP_H

#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_line_reader.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/read_whole_stream.h>

#include <cstdint>
#include <cstring>
#include <istream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

struct PLY_property
{
  std::string name;
  std::string type;       ///< value type, or item type of a list
  std::string count_type; ///< empty unless a list
};

struct PLY_element
{
  std::string name;
  long long count = 0;
  std::vector<PLY_property> properties;
};

/// Reads the values of a PLY body one after another, in text or binary.
class PLY_value_reader
{
public:
  PLY_value_reader(const std::string& content, std::size_t begin, int format, const std::string& source)
    : content_(content), position_(begin), format_(format), source_(source)
  {
    if(format_ == 0)
      text_.str(content_.substr(begin));
  }

  double read(const std::string& type, const std::string& what)
  {
    if(format_ == 0) {
      std::string token;
      if(!(text_ >> token))
        throw Input_error(source_ + ": the file ends while reading " + what);
      const char* b = token.c_str();
      char* e = nullptr;
      const double v = std::strtod(b, &e);
      if(e == b || *e != '\0')
        throw Input_error(source_ + ": expected a number for " + what + ", found '" + token + "'");
      return v;
    }
    const std::size_t size = type_size(type);
    if(position_ + size > content_.size())
      throw Input_error(source_ + ": the file ends while reading " + what + " (truncated binary PLY)");
    unsigned char bytes[8];
    std::memcpy(bytes, content_.data() + position_, size);
    position_ += size;
    const bool big_endian_file = format_ == 2;
    const std::uint16_t probe = 1;
    const bool little_endian_host = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if(big_endian_file == little_endian_host)
      for(std::size_t i = 0; i < size / 2; ++i)
        std::swap(bytes[i], bytes[size - 1 - i]);
    return decode(type, bytes);
  }

  static std::size_t type_size(const std::string& t)
  {
    if(t == "char" || t == "uchar" || t == "int8" || t == "uint8")
      return 1;
    if(t == "short" || t == "ushort" || t == "int16" || t == "uint16")
      return 2;
    if(t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
      return 4;
    if(t == "double" || t == "float64")
      return 8;
    return 0;
  }

private:
  template <class T>
  static double as(const unsigned char* b)
  {
    T v;
    std::memcpy(&v, b, sizeof v);
    return double(v);
  }

  static double decode(const std::string& t, const unsigned char* b)
  {
    if(t == "char" || t == "int8") return as<std::int8_t>(b);
    if(t == "uchar" || t == "uint8") return as<std::uint8_t>(b);
    if(t == "short" || t == "int16") return as<std::int16_t>(b);
    if(t == "ushort" || t == "uint16") return as<std::uint16_t>(b);
    if(t == "int" || t == "int32") return as<std::int32_t>(b);
    if(t == "uint" || t == "uint32") return as<std::uint32_t>(b);
    if(t == "float" || t == "float32") return as<float>(b);
    return as<double>(b);
  }

  const std::string& content_;
  std::size_t position_;
  int format_; // 0 ascii, 1 little endian, 2 big endian
  std::string source_;
  std::istringstream text_;
};

template <class Point_3>
void read_PLY_soup(std::istream& in, const std::string& default_patch, Tagged_triangle_soup<Point_3>& soup)
{
  const std::string content = read_whole_stream(in);
  if(content.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Input_error(soup.source + ": the file is empty");
  const std::size_t header_end = content.find("end_header");
  if(content.compare(0, 3, "ply") != 0)
    throw Input_error(soup.source + ": not a PLY file (it does not start with 'ply')");
  if(header_end == std::string::npos)
    throw Input_error(soup.source + ": the PLY header has no 'end_header'");
  std::size_t body = content.find('\n', header_end);
  body = body == std::string::npos ? content.size() : body + 1;

  std::istringstream header_text(content.substr(0, header_end));
  Text_line_reader reader(header_text, soup.source);
  int format = -1;
  std::vector<PLY_element> elements;
  std::map<long long, std::string> names_of_patches;
  while(reader.next_significant_line('\0')) {
    const auto& tok = reader.tokens();
    if(tok[0] == "ply" || tok[0] == "obj_info") {
    } else if(tok[0] == "format") {
      if(tok.size() < 2)
        reader.fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if(tok[1] == "ascii") format = 0;
      else if(tok[1] == "binary_little_endian") format = 1;
      else if(tok[1] == "binary_big_endian") format = 2;
      else reader.fail("unknown PLY format '" + tok[1] + "'");
    } else if(tok[0] == "comment") {
      if(tok.size() >= 4 && tok[1] == "patch")
        names_of_patches[reader.to_integer(tok[2], "a patch id")] = reader.rest_after_tokens(3);
    } else if(tok[0] == "element") {
      if(tok.size() != 3)
        reader.fail("expected 'element NAME COUNT'");
      PLY_element e;
      e.name = tok[1];
      e.count = reader.to_integer(tok[2], "an element count");
      if(e.count < 0)
        reader.fail("negative element count");
      elements.push_back(e);
    } else if(tok[0] == "property") {
      if(elements.empty())
        reader.fail("'property' before any 'element'");
      PLY_property p;
      if(tok.size() == 5 && tok[1] == "list") {
        p.count_type = tok[2];
        p.type = tok[3];
        p.name = tok[4];
        if(PLY_value_reader::type_size(p.count_type) == 0)
          reader.fail("unknown PLY type '" + p.count_type + "'");
      } else if(tok.size() == 3) {
        p.type = tok[1];
        p.name = tok[2];
      } else {
        reader.fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      if(PLY_value_reader::type_size(p.type) == 0)
        reader.fail("unknown PLY type '" + p.type + "'");
      elements.back().properties.push_back(p);
    } else {
      reader.fail("unexpected '" + tok[0] + "' in the PLY header");
    }
  }
  if(format < 0)
    throw Input_error(soup.source + ": the PLY header has no 'format' line");

  PLY_value_reader values(content, body, format, soup.source);
  bool has_patch_property = false;
  std::map<long long, Patch_id> patch_of_value;
  std::vector<std::size_t> polygon;
  bool vertices_read = false;
  for(const PLY_element& e : elements) {
    for(long long i = 0; i < e.count; ++i) {
      const std::string what = e.name + " " + std::to_string(i);
      double x = 0, y = 0, z = 0;
      bool has_indices = false;
      long long patch_value = 0;
      polygon.clear();
      for(const PLY_property& p : e.properties) {
        if(!p.count_type.empty()) {
          const double n = values.read(p.count_type, "the list size of " + what);
          if(n < 0 || n != double((long long)n))
            throw Input_error(soup.source + ": " + what + " has an invalid list size");
          const bool indices = e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
          for(long long k = 0; k < (long long)n; ++k) {
            const double v = values.read(p.type, "the list of " + what);
            if(indices) {
              if(v < 0 || v != double((long long)v))
                throw Input_error(soup.source + ": " + what + " has an invalid vertex index");
              polygon.push_back(std::size_t(v));
            }
          }
          has_indices = has_indices || indices;
        } else {
          const double v = values.read(p.type, p.name + " of " + what);
          if(p.name == "x") x = v;
          else if(p.name == "y") y = v;
          else if(p.name == "z") z = v;
          else if(e.name == "face" && (p.name == "patch" || p.name == "patch_id")) {
            patch_value = (long long)v;
            has_patch_property = true;
          }
        }
      }
      if(e.name == "vertex") {
        soup.add_point(x, y, z, what);
        vertices_read = true;
      } else if(e.name == "face") {
        if(!vertices_read && e.count > 0)
          throw Input_error(soup.source + ": faces come before the vertices");
        if(!has_indices)
          throw Input_error(soup.source + ": the face element has no 'vertex_indices' list");
        auto found = patch_of_value.find(patch_value);
        if(found == patch_of_value.end()) {
          const auto named = names_of_patches.find(patch_value);
          std::string name = named != names_of_patches.end()
                               ? named->second
                               : (has_patch_property ? "patch_" + std::to_string(patch_value) : default_patch);
          found = patch_of_value.emplace(patch_value, soup.add_patch(name)).first;
        }
        soup.add_polygon(polygon, found->second, std::size_t(i), what);
      }
    }
  }
  soup.untagged = !has_patch_property;
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_PLY_SOUP_H
