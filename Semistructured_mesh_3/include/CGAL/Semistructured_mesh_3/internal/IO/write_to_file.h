// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_to_file: the filename overloads of the writers open the file, let the
// stream writer fill it, and turn every failure (cannot open, disk full,
// stream error) into an Input_error that names the file.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_WRITE_TO_FILE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_WRITE_TO_FILE_H

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <fstream>
#include <ostream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// Throws an Input_error if `os` went bad while `writer` wrote to it.
inline void check_stream(const std::ostream& os, const char* writer, const std::string& destination)
{
  if(!os)
    throw Input_error(std::string(writer) + ": could not write " + destination);
}

template <class Write_to_stream>
void write_to_file(const std::string& filename, const char* writer, Write_to_stream write_to_stream)
{
  // Binary mode: the bytes we format are the bytes in the file, on every platform.
  std::ofstream os(filename, std::ios::out | std::ios::binary | std::ios::trunc);
  if(!os)
    throw Input_error(std::string(writer) + ": cannot open '" + filename + "' for writing");
  write_to_stream(os);
  os.flush();
  check_stream(os, writer, "'" + filename + "'");
  os.close();
  check_stream(os, writer, "'" + filename + "'");
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_WRITE_TO_FILE_H
