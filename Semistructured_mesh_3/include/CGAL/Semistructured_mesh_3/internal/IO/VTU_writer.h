// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of write_VTU(): one VTK XML UnstructuredGrid (ASCII, or binary
// in a base64 AppendedData block) holding the
// volume cells and, in the same grid, the boundary faces as 2D cells, so one
// file shows both the cells and the patches (threshold on "dimension").

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTU_WRITER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTU_WRITER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/Point_data.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/VTK_prism_vertex_order.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/check_mesh_for_writing.h>

#ifdef CGAL_SSM3_USE_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// How write_VTU() stores the arrays.
enum class VTU_encoding {
  ascii,  ///< numbers as text inside each DataArray (readable, about 3x larger and slower)
  binary, ///< little-endian bytes, base64, in one AppendedData block (header_type UInt64)
  /// as `binary`, each array compressed with zlib in blocks of 64 KiB (VTK's
  /// vtkZLibDataCompressor); needs zlib at build time (`CGAL_SSM3_USE_ZLIB`)
  compressed
};

/// \ingroup PkgSemistructuredMesh3IO
/// True if this build writes zlib-compressed VTU (`VTU_encoding::compressed`).
inline constexpr bool vtu_compression_support()
{
#ifdef CGAL_SSM3_USE_ZLIB
  return true;
#else
  return false;
#endif
}

namespace internal {

/// `text` made safe inside an XML attribute value or comment.
inline std::string xml_escaped(const std::string& text)
{
  std::string out;
  for(char c : text) {
    switch(c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    case '\'':
      out += "&apos;";
      break;
    case '-':
      out += "&#45;";
      break; // "--" may not appear in a comment
    default:
      out += c;
    }
  }
  return out;
}

/// Checks named arrays (Point_data or Cell_data) of `count` entries each: `what` is "point" or "cell",
/// `entry` "vertex" or "cell".
template <class Data>
void check_data_arrays(const std::vector<Data>& arrays, std::size_t count, const char* what, const char* entry)
{
  for(const Data& data : arrays) {
    if(data.name.empty())
      throw Input_error(std::string("write_VTU: a ") + what + " data array has an empty name");
    if(data.number_of_components < 1)
      throw Input_error(std::string("write_VTU: ") + what + " data '" + data.name + "' has " +
                        std::to_string(data.number_of_components) + " components (at least 1 needed)");
    if(data.values.size() != std::size_t(data.number_of_components) * count)
      throw Input_error(std::string("write_VTU: ") + what + " data '" + data.name + "' holds " +
                        std::to_string(data.values.size()) + " values, expected " +
                        std::to_string(data.number_of_components) + " per " + entry + " x " + std::to_string(count) +
                        " " + entry + (std::string(entry) == "vertex" ? "ices" : "s"));
    for(std::size_t i = 0; i < data.values.size(); ++i)
      if(!std::isfinite(data.values[i]))
        throw Input_error(std::string("write_VTU: ") + what + " data '" + data.name + "' has a non-finite value at " +
                          entry + " " + std::to_string(i / std::size_t(data.number_of_components)));
  }
}

inline void check_point_data(const std::vector<Point_data>& point_data, std::size_t number_of_vertices)
{
  check_data_arrays(point_data, number_of_vertices, "point", "vertex");
}

/// Base64 of a byte stream, written to `out` as it comes (RFC 4648, '=' padding at the end).
class Base64_writer
{
public:
  explicit Base64_writer(Text_writer& out) : out_(out) {}
  void put(const void* data, std::size_t size)
  {
    const unsigned char* bytes = static_cast<const unsigned char*>(data);
    for(std::size_t i = 0; i < size; ++i) {
      group_[held_++] = bytes[i];
      if(held_ == 3)
        emit(3);
    }
  }
  void finish()
  {
    if(held_ > 0)
      emit(held_);
  }

private:
  void emit(int count)
  {
    static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for(int i = count; i < 3; ++i)
      group_[i] = 0;
    const unsigned v = (unsigned(group_[0]) << 16) | (unsigned(group_[1]) << 8) | unsigned(group_[2]);
    char text[4] = {alphabet[(v >> 18) & 63], alphabet[(v >> 12) & 63], alphabet[(v >> 6) & 63], alphabet[v & 63]};
    if(count < 3)
      text[3] = '=';
    if(count < 2)
      text[2] = '=';
    out_ << std::string_view(text, 4);
    held_ = 0;
  }
  Text_writer& out_;
  unsigned char group_[3] = {0, 0, 0};
  int held_ = 0;
};

/// The DataArrays of one VTU file, written as text in place or gathered for
/// the AppendedData block at the end: per array its byte count (UInt64) and
/// its bytes, the two in one base64 block (VTK's encoding; raw bytes would be
/// smaller, but meshio's reader of raw blocks mistakes arrays whose offsets
/// collide once it has re-encoded them).
class VTU_arrays
{
public:
  VTU_arrays(Text_writer& out, VTU_encoding encoding)
    : out_(out), binary_(encoding != VTU_encoding::ascii), compressed_(encoding == VTU_encoding::compressed)
  {
#ifndef CGAL_SSM3_USE_ZLIB
    if(compressed_)
      throw Input_error("write_VTU: compressed VTU needs zlib, and this program was built without it (Debian: "
                        "zlib1g-dev); write binary or ascii VTU");
#endif
  }

  /// One DataArray of `count` tuples of `components` values; `value(i)` gives value `i` (tuple-major) as `T`.
  template <class T, class Value>
  void write(const char* indent, const char* vtk_type, const std::string& name, int components, std::size_t count,
             const Value& value)
  {
    out_ << indent << "<DataArray type=\"" << vtk_type << "\"";
    if(!name.empty())
      out_ << " Name=\"" << xml_escaped(name) << "\"";
    if(components != 1)
      out_ << " NumberOfComponents=\"" << components << "\"";
    const std::size_t n = count * std::size_t(components);
    if(compressed_) {
      // compressed now (the offsets need the sizes), written at the end: the header and the blocks, each in base64
      std::vector<unsigned char> raw(n * sizeof(T));
      for(std::size_t i = 0; i < n; ++i) {
        const T v = T(value(i));
        std::memcpy(raw.data() + i * sizeof(T), &v, sizeof v);
      }
      auto block = std::make_shared<Compressed_array>(compress(raw));
      out_ << " format=\"appended\" offset=\"" << offset_ << "\"/>\n";
      offset_ += 4 * ((block->header.size() * sizeof(std::uint64_t) + 2) / 3) + 4 * ((block->bytes.size() + 2) / 3);
      emitters_.push_back([this, block] {
        Base64_writer header(out_);
        header.put(block->header.data(), block->header.size() * sizeof(std::uint64_t));
        header.finish();
        Base64_writer bytes(out_);
        bytes.put(block->bytes.data(), block->bytes.size());
        bytes.finish();
      });
      return;
    }
    if(binary_) {
      // the bytes go to the AppendedData block at the end, in the order of the arrays
      out_ << " format=\"appended\" offset=\"" << offset_ << "\"/>\n";
      offset_ += 4 * ((sizeof(std::uint64_t) + n * sizeof(T) + 2) / 3);
      emitters_.push_back([this, n, value] {
        Base64_writer base64(out_);
        const std::uint64_t bytes = std::uint64_t(n * sizeof(T));
        base64.put(&bytes, sizeof bytes);
        for(std::size_t i = 0; i < n; ++i) {
          const T v = T(value(i));
          base64.put(&v, sizeof v);
        }
        base64.finish();
      });
      return;
    }
    out_ << " format=\"ascii\">\n";
    // a tuple per line; single values twelve to a line
    const std::size_t per_line = components == 1 ? 12 : std::size_t(components);
    for(std::size_t i = 0; i < n; ++i) {
      if(i % per_line == 0)
        out_ << (i == 0 ? "" : "\n") << indent << ' ';
      out_ << ' ' << T(value(i));
    }
    out_ << (n > 0 ? "\n" : "") << indent << "</DataArray>\n";
  }

  bool binary() const { return binary_; }
  bool compressed() const { return compressed_; }

  /// The AppendedData block (binary only), after the grid: each array's byte count (UInt64), then its bytes.
  void finish()
  {
    if(!binary_)
      return;
    out_ << "  <AppendedData encoding=\"base64\">\n   _";
    for(const auto& emit : emitters_)
      emit();
    out_ << "\n  </AppendedData>\n";
  }

private:
  /// An array compressed as VTK reads it: the header (number of blocks, block
  /// size, size of the last block, compressed size of each block) and the blocks.
  struct Compressed_array
  {
    std::vector<std::uint64_t> header;
    std::vector<unsigned char> bytes;
  };

  static Compressed_array compress(const std::vector<unsigned char>& raw)
  {
    Compressed_array out;
    const std::size_t block_size = 65536;
    const std::size_t blocks = (raw.size() + block_size - 1) / block_size;
    out.header = {std::uint64_t(blocks), std::uint64_t(block_size),
                  std::uint64_t(blocks == 0 ? 0 : raw.size() - (blocks - 1) * block_size)};
#ifdef CGAL_SSM3_USE_ZLIB
    std::vector<unsigned char> buffer(compressBound(uLong(block_size)));
    for(std::size_t b = 0; b < blocks; ++b) {
      const std::size_t size = (std::min)(block_size, raw.size() - b * block_size);
      uLongf length = uLongf(buffer.size());
      // level 1: most of the size for a fraction of the time of the default level
      if(compress2(buffer.data(), &length, raw.data() + b * block_size, uLong(size), 1) != Z_OK)
        throw Error("write_VTU: zlib could not compress an array");
      out.header.push_back(std::uint64_t(length));
      out.bytes.insert(out.bytes.end(), buffer.begin(), buffer.begin() + std::ptrdiff_t(length));
    }
#endif
    return out;
  }

  Text_writer& out_;
  bool binary_, compressed_;
  std::uint64_t offset_ = 0;
  std::vector<std::function<void()>> emitters_;
};

template <class GT>
void write_VTU(std::ostream& os, const Hybrid_mesh_3<GT>& mesh, const std::vector<Point_data>& point_data,
               const std::vector<Cell_data>& cell_data = {}, VTU_encoding encoding = VTU_encoding::ascii)
{
  check_mesh_for_writing(mesh, "write_VTU");
  check_point_data(point_data, mesh.number_of_vertices());
  const std::size_t number_of_cells = mesh.number_of_cells() + mesh.number_of_boundary_faces();
  check_data_arrays(cell_data, number_of_cells, "cell", "cell");
  for(const Cell_data& data : cell_data)
    for(const char* taken : {"patch", "region", "layer", "dimension"})
      if(data.name == taken)
        throw Input_error("write_VTU: cell data '" + data.name + "' takes the name of an array written always");

  Text_writer out(os);
  VTU_arrays arrays(out, encoding);
  out << "<?xml version=\"1.0\"?>\n";
  // The patch names once more for a reader of the raw file.
  out << "<!-- Semistructured_mesh_3 hybrid mesh. Cell data: patch (boundary faces; -1 on volume cells), "
         "region (0 boundary_layer, 1 transition, 2 interior; -1 on faces), layer (1 at the wall; -1 on faces), "
         "dimension (3 cells, 2 faces). Patches:";
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
    out << ' ' << p << "=&quot;" << xml_escaped(mesh.patch_names()[p]) << "&quot;";
  out << " -->\n";
  out << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\""
      << (arrays.binary() ? " header_type=\"UInt64\"" : "")
      << (arrays.compressed() ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n  <UnstructuredGrid>\n";
  // Patch names as FieldData: one single-value Int32 array per patch, named after
  // it and holding its id (the "patch" cell data value), readable by ParaView and meshio.
  if(mesh.number_of_patches() > 0) {
    out << "    <FieldData>\n";
    for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
      out << "      <DataArray type=\"Int32\" Name=\"" << xml_escaped(mesh.patch_names()[p])
          << "\" NumberOfTuples=\"1\" format=\"ascii\">" << p << "</DataArray>\n";
    out << "    </FieldData>\n";
  }
  out << "    <Piece NumberOfPoints=\"" << mesh.number_of_vertices() << "\" NumberOfCells=\"" << number_of_cells
      << "\">\n";
  const char* indent = "        ";

  if(!point_data.empty()) {
    out << "      <PointData>\n";
    for(const Point_data& data : point_data)
      arrays.write<double>(indent, "Float64", data.name, data.number_of_components, mesh.number_of_vertices(),
                           [&](std::size_t i) { return data.values[i]; });
    out << "      </PointData>\n";
  }

  // Cell data, in the order the cells are written: tetrahedra, pyramids, prisms, triangles, quadrilaterals.
  const std::size_t t = mesh.tetrahedra().size(), y = mesh.pyramids().size(), w = mesh.prisms().size(),
                    f3 = mesh.boundary_triangles().size();
  const std::size_t volume_cells = t + y + w;
  // the volume cell i: its region and layer
  auto volume_field = [&](std::size_t i, auto field) -> std::int32_t {
    if(i < t)
      return field(mesh.tetrahedra()[i]);
    if(i < t + y)
      return field(mesh.pyramids()[i - t]);
    return field(mesh.prisms()[i - t - y]);
  };
  auto face_patch = [&](std::size_t i) -> std::int32_t {
    return i < f3 ? std::int32_t(mesh.boundary_triangles()[i].patch)
                  : std::int32_t(mesh.boundary_quadrilaterals()[i - f3].patch);
  };
  out << "      <CellData Scalars=\"patch\">\n";
  arrays.write<std::int32_t>(indent, "Int32", "patch", 1, number_of_cells, [&](std::size_t i) {
    return i < volume_cells ? std::int32_t(-1) : face_patch(i - volume_cells);
  });
  arrays.write<std::int32_t>(indent, "Int32", "region", 1, number_of_cells, [&](std::size_t i) {
    return i < volume_cells ? volume_field(i, [](const auto& c) { return std::int32_t(c.region); }) : std::int32_t(-1);
  });
  arrays.write<std::int32_t>(indent, "Int32", "layer", 1, number_of_cells, [&](std::size_t i) {
    return i < volume_cells ? volume_field(i, [](const auto& c) { return std::int32_t(c.layer); }) : std::int32_t(-1);
  });
  arrays.write<std::int32_t>(indent, "Int32", "dimension", 1, number_of_cells,
                             [&](std::size_t i) { return std::int32_t(i < volume_cells ? 3 : 2); });
  for(const Cell_data& data : cell_data)
    arrays.write<double>(indent, "Float64", data.name, data.number_of_components, number_of_cells,
                         [&](std::size_t i) { return data.values[i]; });
  out << "      </CellData>\n";

  out << "      <Points>\n";
  arrays.write<double>(indent, "Float64", "", 3, mesh.number_of_vertices(), [&](std::size_t i) {
    const auto& p = mesh.point(Vertex_index(i / 3));
    return CGAL::to_double(i % 3 == 0 ? p.x() : i % 3 == 1 ? p.y() : p.z());
  });
  out << "      </Points>\n";

  // connectivity, element after element in the order above (prisms in VTK's wedge order)
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  connectivity.reserve(4 * t + 5 * y + 6 * w + 3 * f3 + 4 * mesh.boundary_quadrilaterals().size());
  offsets.reserve(number_of_cells);
  types.reserve(number_of_cells);
  auto add = [&](const auto& elements, const int* order, std::uint8_t vtk_type) {
    for(const auto& e : elements) {
      for(std::size_t i = 0; i < e.vertices.size(); ++i)
        connectivity.push_back(std::int64_t(e.vertices[order ? std::size_t(order[i]) : i]));
      offsets.push_back(std::int64_t(connectivity.size()));
      types.push_back(vtk_type);
    }
  };
  add(mesh.tetrahedra(), nullptr, 10);
  add(mesh.pyramids(), nullptr, 14);
  add(mesh.prisms(), vtk_prism_vertex_order, 13);
  add(mesh.boundary_triangles(), nullptr, 5);
  add(mesh.boundary_quadrilaterals(), nullptr, 9);
  out << "      <Cells>\n";
  // 32-bit indices where they fit (half the bytes), 64-bit otherwise
  if(connectivity.size() < std::size_t(std::numeric_limits<std::int32_t>::max())) {
    arrays.write<std::int32_t>(indent, "Int32", "connectivity", 1, connectivity.size(),
                               [&](std::size_t i) { return connectivity[i]; });
    arrays.write<std::int32_t>(indent, "Int32", "offsets", 1, offsets.size(), [&](std::size_t i) { return offsets[i]; });
  } else {
    arrays.write<std::int64_t>(indent, "Int64", "connectivity", 1, connectivity.size(),
                               [&](std::size_t i) { return connectivity[i]; });
    arrays.write<std::int64_t>(indent, "Int64", "offsets", 1, offsets.size(),
                               [&](std::size_t i) { return offsets[i]; });
  }
  arrays.write<std::uint8_t>(indent, "UInt8", "types", 1, types.size(), [&](std::size_t i) { return types[i]; });
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  arrays.finish();
  out << "</VTKFile>\n";
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTU_WRITER_H
