// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of write_VTU(): one VTK XML UnstructuredGrid (ASCII) holding the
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

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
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

/// One Float64 DataArray of `data.number_of_components` per entry, `count` entries.
template <class Data>
void write_data_array(Text_writer& out, const Data& data, std::size_t count)
{
  out << "        <DataArray type=\"Float64\" Name=\"" << xml_escaped(data.name) << "\" NumberOfComponents=\""
      << data.number_of_components << "\" format=\"ascii\">\n";
  for(std::size_t e = 0; e < count; ++e) {
    out << "         ";
    for(int c = 0; c < data.number_of_components; ++c)
      out << ' ' << data.values[e * std::size_t(data.number_of_components) + std::size_t(c)];
    out << '\n';
  }
  out << "        </DataArray>\n";
}

template <class GT>
void write_VTU(std::ostream& os, const Hybrid_mesh_3<GT>& mesh, const std::vector<Point_data>& point_data,
               const std::vector<Cell_data>& cell_data = {})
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
  out << "<?xml version=\"1.0\"?>\n";
  // The patch names once more for a reader of the raw file.
  out << "<!-- Semistructured_mesh_3 hybrid mesh. Cell data: patch (boundary faces; -1 on volume cells), "
         "region (0 boundary_layer, 1 transition, 2 interior; -1 on faces), layer (1 at the wall; -1 on faces), "
         "dimension (3 cells, 2 faces). Patches:";
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
    out << ' ' << p << "=&quot;" << xml_escaped(mesh.patch_names()[p]) << "&quot;";
  out << " -->\n";
  out << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n";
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

  if(!point_data.empty()) {
    out << "      <PointData>\n";
    for(const Point_data& data : point_data)
      write_data_array(out, data, mesh.number_of_vertices());
    out << "      </PointData>\n";
  }

  // Cell data, in the order the cells are written: tetrahedra, pyramids, prisms, triangles, quadrilaterals.
  auto write_cell_array = [&](const char* name, auto volume_value, auto face_value) {
    out << "        <DataArray type=\"Int32\" Name=\"" << name << "\" format=\"ascii\">\n";
    auto volume = [&](const auto& cells) {
      for(const auto& cell : cells)
        out << ' ' << volume_value(cell);
    };
    auto faces = [&](const auto& faces) {
      for(const auto& face : faces)
        out << ' ' << face_value(face);
    };
    volume(mesh.tetrahedra());
    volume(mesh.pyramids());
    volume(mesh.prisms());
    faces(mesh.boundary_triangles());
    faces(mesh.boundary_quadrilaterals());
    out << "\n        </DataArray>\n";
  };
  out << "      <CellData Scalars=\"patch\">\n";
  write_cell_array(
      "patch", [](const auto&) { return std::int32_t(-1); }, [](const auto& f) { return std::int32_t(f.patch); });
  write_cell_array(
      "region", [](const auto& c) { return std::int32_t(c.region); }, [](const auto&) { return std::int32_t(-1); });
  write_cell_array(
      "layer", [](const auto& c) { return std::int32_t(c.layer); }, [](const auto&) { return std::int32_t(-1); });
  write_cell_array(
      "dimension", [](const auto&) { return std::int32_t(3); }, [](const auto&) { return std::int32_t(2); });
  for(const Cell_data& data : cell_data)
    write_data_array(out, data, number_of_cells);
  out << "      </CellData>\n";

  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const auto& p : mesh.points())
    out << "          " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z())
        << '\n';
  out << "        </DataArray>\n      </Points>\n";

  out << "      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  auto connectivity = [&](const auto& elements, const int* order) {
    for(const auto& e : elements) {
      out << "         ";
      for(std::size_t i = 0; i < e.vertices.size(); ++i)
        out << ' ' << e.vertices[order ? std::size_t(order[i]) : i];
      out << '\n';
    }
  };
  connectivity(mesh.tetrahedra(), nullptr);
  connectivity(mesh.pyramids(), nullptr);
  connectivity(mesh.prisms(), vtk_prism_vertex_order);
  connectivity(mesh.boundary_triangles(), nullptr);
  connectivity(mesh.boundary_quadrilaterals(), nullptr);
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::int64_t offset = 0;
  auto offsets = [&](std::size_t count, int size) {
    for(std::size_t i = 0; i < count; ++i) {
      offset += size;
      out << ' ' << offset;
    }
  };
  offsets(mesh.tetrahedra().size(), 4);
  offsets(mesh.pyramids().size(), 5);
  offsets(mesh.prisms().size(), 6);
  offsets(mesh.boundary_triangles().size(), 3);
  offsets(mesh.boundary_quadrilaterals().size(), 4);
  out << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  auto types = [&](std::size_t count, int vtk_type) {
    for(std::size_t i = 0; i < count; ++i)
      out << ' ' << vtk_type;
  };
  types(mesh.tetrahedra().size(), 10);
  types(mesh.pyramids().size(), 14);
  types(mesh.prisms().size(), 13);
  types(mesh.boundary_triangles().size(), 5);
  types(mesh.boundary_quadrilaterals().size(), 9);
  out << "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTU_WRITER_H
