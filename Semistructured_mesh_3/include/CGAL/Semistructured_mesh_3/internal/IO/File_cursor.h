// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// File_cursor: reads a whole file held in memory, as whitespace-separated
// tokens or as raw little-endian binary values, in any mix (Gmsh's binary
// files interleave the two). Every read checks what is left, so a truncated
// or corrupt file ends in an Input_error that names the file, the line (and
// byte offset in binary data), the section and what was wrong -- never in a
// read past the end. Numbers are parsed strictly with std::from_chars:
// "abc", "1.5x" or "-3" where a count is due are refused, not read as 0.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_FILE_CURSOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_FILE_CURSOR_H

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

class File_cursor
{
public:
  File_cursor(std::string data, std::string source) : data_(std::move(data)), source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  std::size_t position() const { return position_; }
  std::size_t size() const { return data_.size(); }
  std::size_t remaining() const { return data_.size() - position_; }

  /// The section named in error messages ("$Nodes"), empty outside sections.
  void set_section(std::string section) { section_ = std::move(section); }

  /// Throws the Input_error "file: line L[, byte B][, $Section]: what".
  [[noreturn]] void fail(const std::string& what, bool in_binary_data = false) const
  {
    const std::size_t at = in_binary_data ? position_ : token_start_;
    const std::size_t line = 1 + std::size_t(std::count(data_.begin(), data_.begin() + std::ptrdiff_t(at), '\n'));
    std::string message = source_ + ": line " + std::to_string(line);
    if(in_binary_data)
      message += " (byte " + std::to_string(at) + ")";
    if(!section_.empty())
      message += ", " + section_;
    throw Input_error(message + ": " + what);
  }

  /// Skips blanks and line ends; true if nothing is left.
  bool at_end()
  {
    skip_whitespace();
    return position_ == data_.size();
  }

  /// True if the next token opens or closes a section ("$..."): in ASCII
  /// data, a list that ends before its announced count.
  bool section_marker_next()
  {
    skip_whitespace();
    token_start_ = position_;
    return position_ < data_.size() && data_[position_] == '$';
  }

  /// The next whitespace-separated token; fails at the end of the file.
  std::string_view next_token(const std::string& expected)
  {
    skip_whitespace();
    token_start_ = position_;
    if(position_ == data_.size())
      fail("the file ends where " + expected + " was expected");
    const std::size_t begin = position_;
    while(position_ < data_.size() && !is_space(data_[position_]))
      ++position_;
    return std::string_view(data_.data() + begin, position_ - begin);
  }

  /// Fails unless the next token is `token`.
  void expect(std::string_view token)
  {
    const std::string_view found = next_token(std::string(token));
    if(found != token)
      fail("expected " + std::string(token) + " but found '" + shortened(found) + "'");
  }

  std::uint64_t read_unsigned(const std::string& what)
  {
    const std::string_view token = next_token(what);
    std::uint64_t value = 0;
    const char* first = token.data() + (token.size() > 1 && token[0] == '+' ? 1 : 0);
    const auto result = std::from_chars(first, token.data() + token.size(), value);
    if(result.ec == std::errc::result_out_of_range)
      fail("the number '" + shortened(token) + "' (" + what + ") is too large");
    if(result.ec != std::errc() || result.ptr != token.data() + token.size())
      fail("'" + shortened(token) + "' is not a valid " + what);
    return value;
  }

  std::int64_t read_signed(const std::string& what)
  {
    const std::string_view token = next_token(what);
    std::int64_t value = 0;
    const char* first = token.data() + (token.size() > 1 && token[0] == '+' ? 1 : 0);
    const auto result = std::from_chars(first, token.data() + token.size(), value);
    if(result.ec == std::errc::result_out_of_range)
      fail("the number '" + shortened(token) + "' (" + what + ") is out of range");
    if(result.ec != std::errc() || result.ptr != token.data() + token.size())
      fail("'" + shortened(token) + "' is not a valid " + what);
    return value;
  }

  /// A decimal number; "nan" and "inf" are read (the caller decides on them).
  /// With `saturate`, a number beyond the range of a double is read as an
  /// infinity of its sign (gmsh writes the bounding box of a discrete entity
  /// as -1.797693134862316e+308, the largest double rounded up), else refused.
  double read_double(const std::string& what, bool saturate = false)
  {
    const std::string_view token = next_token(what);
    double value = 0;
    const char* first = token.data() + (token.size() > 1 && token[0] == '+' ? 1 : 0);
    const auto result = std::from_chars(first, token.data() + token.size(), value);
    if(result.ec == std::errc::result_out_of_range && saturate && result.ptr == token.data() + token.size()) {
      const double saturated = std::strtod(std::string(token).c_str(), nullptr); // +-HUGE_VAL on overflow
      if(std::isinf(saturated))
        return saturated;
    }
    if(result.ec == std::errc::result_out_of_range)
      fail("the number '" + shortened(token) + "' (" + what + ") is out of range");
    if(result.ec != std::errc() || result.ptr != token.data() + token.size())
      fail("'" + shortened(token) + "' is not a valid " + what);
    return value;
  }

  /// A double-quoted string on the current line (quotes removed).
  std::string read_quoted(const std::string& what)
  {
    skip_whitespace();
    token_start_ = position_;
    if(position_ == data_.size())
      fail("the file ends where " + what + " was expected");
    if(data_[position_] != '"')
      fail(what + " must be written between double quotes");
    const std::size_t begin = ++position_;
    while(position_ < data_.size() && data_[position_] != '"' && data_[position_] != '\n')
      ++position_;
    if(position_ == data_.size() || data_[position_] != '"')
      fail(what + " has no closing double quote");
    return data_.substr(begin, position_++ - begin);
  }

  /// Ends the ASCII line that precedes binary data: only blanks, then one line end.
  void end_line_before_binary_data()
  {
    while(position_ < data_.size() && (data_[position_] == ' ' || data_[position_] == '\t' || data_[position_] == '\r'))
      ++position_;
    if(position_ == data_.size() || data_[position_] != '\n')
      fail("expected the end of the line before binary data", true);
    ++position_;
  }

  /// A little-endian value of type T, copied from the bytes at the cursor.
  template <class T> T read_binary(const std::string& what)
  {
    static_assert(std::is_trivially_copyable_v<T>);
    if(remaining() < sizeof(T))
      fail("the file ends inside binary data (" + what + ")", true);
    T value;
    std::memcpy(&value, data_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }

  /// Moves past the line "$End<name>" closing section `name`; fails if there is none.
  void skip_section(const std::string& name)
  {
    const std::string end = "$End" + name;
    std::size_t at = position_;
    while(true) {
      at = data_.find(end, at);
      if(at == std::string::npos)
        fail("the section $" + name + " is not closed by " + end);
      const bool starts_line = at == 0 || data_[at - 1] == '\n' || data_[at - 1] == '\r';
      const std::size_t after = at + end.size();
      if(starts_line && (after == data_.size() || is_space(data_[after]))) {
        position_ = after;
        return;
      }
      at = after;
    }
  }

  static std::string shortened(std::string_view token)
  {
    std::string text(token.substr(0, 40));
    for(char& c : text)
      if(static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
        c = '?';
    return token.size() > 40 ? text + "..." : text;
  }

private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  void skip_whitespace()
  {
    while(position_ < data_.size() && is_space(data_[position_]))
      ++position_;
  }

  std::string data_;
  std::string source_;
  std::string section_;
  std::size_t position_ = 0;
  std::size_t token_start_ = 0;
};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_FILE_CURSOR_H
