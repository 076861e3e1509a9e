// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The readers parse files held in memory: read_whole_stream() reads what is left
// of a stream into one string, in blocks, into storage reserved up front where
// the stream can tell its size (a file): one copy of the data, where an
// ostringstream grows by doubling and then copies its contents out once more.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_WHOLE_STREAM_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_WHOLE_STREAM_H

#include <istream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// What is left of `is`, whole. Check `is.bad()` afterwards for a read error.
inline std::string read_whole_stream(std::istream& is)
{
  std::string data;
  const std::streampos start = is.tellg();
  if(start != std::streampos(-1) && is.seekg(0, std::ios::end)) {
    const std::streampos end = is.tellg();
    if(end != std::streampos(-1) && end > start)
      data.reserve(std::size_t(end - start));
    is.seekg(start);
  }
  is.clear(is.rdstate() & std::ios::badbit);
  std::vector<char> block(std::size_t(1) << 20);
  while(is) {
    is.read(block.data(), std::streamsize(block.size()));
    data.append(block.data(), std::size_t(is.gcount()));
  }
  return data;
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_WHOLE_STREAM_H
