// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Text_writer: the buffered text output shared by the mesh writers. Numbers go
// through std::to_chars: a double is printed in the shortest form that reads
// back to the same double (never more than max_digits10 = 17 significant
// digits), so every ASCII file we write round-trips bit for bit, and no locale
// can turn the decimal point into a comma.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TEXT_WRITER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TEXT_WRITER_H

#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

class Text_writer
{
public:
  explicit Text_writer(std::ostream& os) : os_(os) { buffer_.reserve(capacity + 64); }
  Text_writer(const Text_writer&) = delete;
  Text_writer& operator=(const Text_writer&) = delete;
  ~Text_writer() { flush(); }

  Text_writer& operator<<(std::string_view text)
  {
    buffer_.append(text);
    spill();
    return *this;
  }
  Text_writer& operator<<(const char* text) { return *this << std::string_view(text); }
  Text_writer& operator<<(const std::string& text) { return *this << std::string_view(text); }
  Text_writer& operator<<(char c)
  {
    buffer_.push_back(c);
    spill();
    return *this;
  }

  template <class Number, class = std::enable_if_t<std::is_arithmetic_v<Number> && !std::is_same_v<Number, char>>>
  Text_writer& operator<<(Number value)
  {
    char text[64];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    buffer_.append(text, result.ptr);
    spill();
    return *this;
  }

  /// Writes the bytes of `value` as they are in memory (binary formats).
  template <class T> void write_raw(const T& value)
  {
    static_assert(std::is_trivially_copyable_v<T>);
    buffer_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    spill();
  }

  void flush()
  {
    if(!buffer_.empty()) {
      os_.write(buffer_.data(), std::streamsize(buffer_.size()));
      buffer_.clear();
    }
  }

private:
  static constexpr std::size_t capacity = 1 << 16;
  void spill()
  {
    if(buffer_.size() >= capacity)
      flush();
  }

  std::ostream& os_;
  std::string buffer_;
};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TEXT_WRITER_H
