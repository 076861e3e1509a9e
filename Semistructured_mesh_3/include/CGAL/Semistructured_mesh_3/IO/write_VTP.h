// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_VTP(): a classified surface mesh as a VTK XML PolyData file (.vtp)
// for ParaView, with the patch of each triangle and the B-rep classification
// of each vertex.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_VTP_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_VTP_H

#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `surface` to `os` as an ASCII VTK XML PolyData: the points, the
/// triangles (`Polys`, in the mesh's orientation), the cell data array
/// `patch` (patch id), the point data arrays `brep_dimension` and
/// `brep_entity`, and the patch names as FieldData (one single-value integer
/// array per patch, named after the patch, holding its id). Coordinates are
/// written with 17 significant digits.
/// \throws Input_error if a point is not finite or the stream fails.
template <class GeomTraits>
void write_VTP(std::ostream& os, const Classified_surface_mesh<GeomTraits>& surface)
{
  const auto& mesh = surface.mesh();
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  std::size_t n = 0;
  for(auto v : mesh.vertices())
    index[std::size_t(v)] = n++;
  const auto precision = os.precision(17);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  os << "<FieldData>\n";
  for(std::size_t p = 0; p < surface.patch_names().size(); ++p)
    os << "<DataArray type=\"Int32\" Name=\"" << surface.patch_names()[p]
       << "\" NumberOfTuples=\"1\" format=\"ascii\">" << p << "</DataArray>\n";
  os << "</FieldData>\n";
  os << "<Piece NumberOfPoints=\"" << mesh.number_of_vertices() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
     << "NumberOfStrips=\"0\" NumberOfPolys=\"" << mesh.number_of_faces() << "\">\n";
  os << "<PointData Scalars=\"brep_dimension\">\n<DataArray type=\"Int32\" Name=\"brep_dimension\" format=\"ascii\">\n";
  for(auto v : mesh.vertices())
    os << surface.dimension(v) << "\n";
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"brep_entity\" format=\"ascii\">\n";
  for(auto v : mesh.vertices())
    os << surface.entity(v) << "\n";
  os << "</DataArray>\n</PointData>\n";
  os << "<CellData Scalars=\"patch\">\n<DataArray type=\"Int32\" Name=\"patch\" format=\"ascii\">\n";
  for(auto f : mesh.faces())
    os << surface.patch(f) << "\n";
  os << "</DataArray>\n</CellData>\n";
  os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Input_error("write_VTP: vertex " + std::to_string(index[std::size_t(v)]) + " is not finite");
    os << x << " " << y << " " << z << "\n";
  }
  os << "</DataArray>\n</Points>\n";
  os << "<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(auto f : mesh.faces()) {
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      os << index[std::size_t(v)] << " ";
    os << "\n";
  }
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for(auto f : mesh.faces()) {
    offset += CGAL::halfedges_around_face(mesh.halfedge(f), mesh).size();
    os << offset << "\n";
  }
  os << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  os.precision(precision);
  if(!os)
    throw Input_error("write_VTP: could not write the stream");
}

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `surface` to the file `filename` (see the stream overload).
/// \throws Input_error naming the file if it cannot be opened or written.
template <class GeomTraits>
void write_VTP(const std::string& filename, const Classified_surface_mesh<GeomTraits>& surface)
{
  std::ofstream out(filename);
  if(!out)
    throw Input_error("write_VTP: cannot open '" + filename + "' for writing");
  write_VTP(out, surface);
  out.close();
  if(!out)
    throw Input_error("write_VTP: could not write '" + filename + "'");
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_VTP_H
