// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Text_line_reader: the line-by-line tokenizer of the ASCII surface readers
// (STL, OBJ, PLY header, OFF). It counts lines so that every refusal says
// "file:line: what is wrong", and parses numbers strictly (no silent 0 for
// "abc", no partial "1.5x").

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TEXT_LINE_READER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TEXT_LINE_READER_H

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <cerrno>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

class Text_line_reader
{
public:
  Text_line_reader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  /// Reads the next line and splits it at white space; false at the end of the stream.
  bool next_line()
  {
    tokens_.clear();
    if(!std::getline(in_, line_))
      return false;
    ++line_number_;
    if(!line_.empty() && line_.back() == '\r')
      line_.pop_back();
    std::istringstream words(line_);
    std::string word;
    while(words >> word)
      tokens_.push_back(word);
    return true;
  }

  /// Reads lines until one has a token that does not start with `comment`
  /// (empty lines are skipped too); false at the end of the stream.
  bool next_significant_line(char comment = '#')
  {
    while(next_line())
      if(!tokens_.empty() && tokens_[0][0] != comment)
        return true;
    return false;
  }

  const std::vector<std::string>& tokens() const { return tokens_; }
  const std::string& line() const { return line_; }
  std::size_t line_number() const { return line_number_; }
  const std::string& source() const { return source_; }

  /// "wing.obj:12", for messages.
  std::string where() const { return source_ + ":" + std::to_string(line_number_); }

  [[noreturn]] void fail(const std::string& what) const { throw Input_error(where() + ": " + what); }

  double to_double(const std::string& token, const char* what) const
  {
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    if(end == begin || *end != '\0')
      fail(std::string("expected a number for ") + what + ", found '" + token + "'");
    return value; // inf/nan are refused where points are added, with the vertex named
  }

  long long to_integer(const std::string& token, const char* what) const
  {
    const char* begin = token.c_str();
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(begin, &end, 10);
    if(end == begin || *end != '\0' || errno == ERANGE)
      fail(std::string("expected an integer for ") + what + ", found '" + token + "'");
    return value;
  }

  /// The rest of the current line after its first `n` tokens, trimmed.
  std::string rest_after_tokens(std::size_t n) const
  {
    std::size_t pos = 0;
    for(std::size_t i = 0; i < n; ++i) {
      pos = line_.find_first_not_of(" \t", pos);
      if(pos == std::string::npos)
        return {};
      pos = line_.find_first_of(" \t", pos);
      if(pos == std::string::npos)
        return {};
    }
    const std::size_t first = line_.find_first_not_of(" \t", pos);
    if(first == std::string::npos)
      return {};
    const std::size_t last = line_.find_last_not_of(" \t");
    return line_.substr(first, last - first + 1);
  }

private:
  std::istream& in_;
  std::string source_;
  std::string line_;
  std::vector<std::string> tokens_;
  std::size_t line_number_ = 0;
};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_TEXT_LINE_READER_H
