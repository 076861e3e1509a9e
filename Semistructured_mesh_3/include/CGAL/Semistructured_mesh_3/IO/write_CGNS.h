// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_CGNS(): a Hybrid_mesh_3 as a CGNS file (the CFD General Notation
// System, read by SU2, Fluent, STAR-CCM+, CFD++, ParaView and most research
// codes), through the CGNS library (Debian: libcgns-dev; link with -lcgns).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_CGNS_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_CGNS_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/check_mesh_for_writing.h>

#include <cgnslib.h>

#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// Throws an Input_error naming `what` and the CGNS library's message if `status` is not CG_OK.
inline void cgns_call(int status, const std::string& filename, const std::string& what)
{
  if(status != CG_OK)
    throw Input_error("write_CGNS: '" + filename + "': " + what + " failed: " + cg_get_error());
}

/// The patch names as CGNS stores them: at most 32 characters, no '/', none empty.
template <class GT>
void check_cgns_patch_names(const Hybrid_mesh_3<GT>& mesh)
{
  check_patch_names(mesh, "write_CGNS", "/");
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p) {
    const std::string& name = mesh.patch_names()[p];
    for(const char* taken : {"Tetrahedra", "Pyramids", "Prisms"})
      if(name == taken)
        throw Input_error("write_CGNS: patch " + std::to_string(p) + " is named '" + name +
                          "', the name of the section of the volume cells of that type");
    for(std::size_t q = 0; q < p; ++q)
      if(mesh.patch_names()[q] == name)
        throw Input_error("write_CGNS: patches " + std::to_string(q) + " and " + std::to_string(p) +
                          " are both named '" + name + "'; CGNS names each boundary condition once");
    if(name.size() > 32)
      throw Input_error("write_CGNS: the name of patch " + std::to_string(p) + " ('" + mesh.patch_names()[p] +
                        "') has " + std::to_string(mesh.patch_names()[p].size()) +
                        " characters; CGNS names hold at most 32");
  }
}

} // namespace internal

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` to the file `filename` as CGNS (the library's default file
/// type, HDF5 in Debian's build): one base of cell dimension 3, one
/// unstructured zone named `"Fluid"` with the coordinates
/// `CoordinateX/Y/Z` (double, data class NormalizedByUnknownDimensional: the
/// units are the input's), the volume cells in one section per type
/// (`Tetrahedra` TETRA_4, `Pyramids` PYRA_5, `Prisms` PENTA_6, numbered
/// first), then the boundary faces in one section per patch, named after
/// the patch (TRI_3, QUAD_4, or MIXED with its element start offsets where
/// a patch has both), which is how
/// SU2 names its markers. Each patch with faces also gets a boundary
/// condition (BC_t) of type `FamilySpecified` over its face elements
/// (GridLocation FaceCenter) and a family of its name. The vertex orders
/// are Hybrid_mesh_3's, which are CGNS's (SIDS element numbering): the
/// base of a pyramid and the bottom of a prism counterclockwise seen from
/// the apex or the top. Patches with no face are left out.
///
/// \throws Input_error if an element uses a missing vertex or patch, a point
/// is not finite, a patch name does not fit CGNS (empty, a '/', more than 32
/// characters), or the CGNS library fails (its message is given).
template <class GT>
void write_CGNS(const std::string& filename, const Hybrid_mesh_3<GT>& mesh)
{
  internal::check_mesh_for_writing(mesh, "write_CGNS");
  internal::check_cgns_patch_names(mesh);
  using internal::cgns_call;
  int file = -1, base = 0, zone = 0;
  cgns_call(cg_open(filename.c_str(), CG_MODE_WRITE, &file), filename, "opening it for writing");
  // close the file whatever happens below
  struct Closer
  {
    int file;
    ~Closer()
    {
      if(file >= 0)
        cg_close(file);
    }
  } closer{file};
  cgns_call(cg_base_write(file, "Base", 3, 3, &base), filename, "writing the base");
  // the mesh's units are the input's, which the file cannot name
  cgns_call(cg_goto(file, base, "end"), filename, "going to the base");
  cgns_call(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)), filename, "writing the data class");
  const std::size_t number_of_cells = mesh.number_of_cells();
  cgsize_t size[3] = {cgsize_t(mesh.number_of_vertices()), cgsize_t(number_of_cells), 0};
  cgns_call(cg_zone_write(file, base, "Fluid", size, CGNS_ENUMV(Unstructured), &zone), filename,
            "writing the zone");

  // coordinates
  {
    std::vector<double> c(mesh.number_of_vertices());
    const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    for(int axis = 0; axis < 3; ++axis) {
      for(std::size_t v = 0; v < c.size(); ++v) {
        const auto& p = mesh.point(Vertex_index(v));
        c[v] = CGAL::to_double(axis == 0 ? p.x() : axis == 1 ? p.y() : p.z());
      }
      int index = 0;
      cgns_call(cg_coord_write(file, base, zone, CGNS_ENUMV(RealDouble), names[axis], c.data(), &index), filename,
                std::string("writing ") + names[axis]);
      // a length: exponents of mass, length, time, temperature, angle
      const float length[5] = {0, 1, 0, 0, 0};
      cgns_call(cg_goto(file, base, "Zone_t", zone, "GridCoordinates_t", 1, "DataArray_t", index, "end"), filename,
                std::string("going to ") + names[axis]);
      cgns_call(cg_exponents_write(CGNS_ENUMV(RealSingle), length), filename,
                std::string("writing the exponents of ") + names[axis]);
    }
  }

  // elements: volume cells by type, then the faces of each patch; CGNS numbers elements from 1
  cgsize_t next = 1;
  auto write_section = [&](const std::string& name, CGNS_ENUMT(ElementType_t) type, cgsize_t count,
                           const std::vector<cgsize_t>& connectivity) {
    int section = 0;
    cgns_call(cg_section_write(file, base, zone, name.c_str(), type, next, next + count - 1, 0, connectivity.data(),
                               &section),
              filename, "writing the section " + name);
    next += count;
  };
  auto volume = [&](const auto& cells, const char* name, CGNS_ENUMT(ElementType_t) type) {
    if(cells.empty())
      return;
    std::vector<cgsize_t> connectivity;
    connectivity.reserve(cells.size() * cells.front().vertices.size());
    for(const auto& cell : cells)
      for(Vertex_index v : cell.vertices)
        connectivity.push_back(cgsize_t(v) + 1);
    write_section(name, type, cgsize_t(cells.size()), connectivity);
  };
  volume(mesh.tetrahedra(), "Tetrahedra", CGNS_ENUMV(TETRA_4));
  volume(mesh.pyramids(), "Pyramids", CGNS_ENUMV(PYRA_5));
  volume(mesh.prisms(), "Prisms", CGNS_ENUMV(PENTA_6));

  const std::size_t patches = mesh.number_of_patches();
  std::vector<std::vector<const std::array<Vertex_index, 3>*>> triangles(patches);
  std::vector<std::vector<const std::array<Vertex_index, 4>*>> quadrilaterals(patches);
  for(const auto& f : mesh.boundary_triangles())
    triangles[std::size_t(f.patch)].push_back(&f.vertices);
  for(const auto& f : mesh.boundary_quadrilaterals())
    quadrilaterals[std::size_t(f.patch)].push_back(&f.vertices);
  for(std::size_t p = 0; p < patches; ++p) {
    const std::size_t count = triangles[p].size() + quadrilaterals[p].size();
    if(count == 0)
      continue;
    const std::string& name = mesh.patch_names()[p];
    const cgsize_t first = next;
    std::vector<cgsize_t> connectivity, offsets{0};
    const bool mixed = !triangles[p].empty() && !quadrilaterals[p].empty();
    // a MIXED section lists each element's type before its vertices, with the start offsets of the elements
    auto add = [&](const auto& vertices, CGNS_ENUMT(ElementType_t) type) {
      if(mixed)
        connectivity.push_back(cgsize_t(type));
      for(Vertex_index v : vertices)
        connectivity.push_back(cgsize_t(v) + 1);
      offsets.push_back(cgsize_t(connectivity.size()));
    };
    for(const auto* t : triangles[p])
      add(*t, CGNS_ENUMV(TRI_3));
    for(const auto* q : quadrilaterals[p])
      add(*q, CGNS_ENUMV(QUAD_4));
    if(mixed) {
      int section = 0;
      cgns_call(cg_poly_section_write(file, base, zone, name.c_str(), CGNS_ENUMV(MIXED), next,
                                      next + cgsize_t(count) - 1, 0, connectivity.data(), offsets.data(), &section),
                filename, "writing the section " + name);
      next += cgsize_t(count);
    } else
      write_section(name, !triangles[p].empty() ? CGNS_ENUMV(TRI_3) : CGNS_ENUMV(QUAD_4), cgsize_t(count),
                    connectivity);
    // the boundary condition over these face elements, and its family
    int family = 0, bc = 0;
    cgns_call(cg_family_write(file, base, name.c_str(), &family), filename, "writing the family " + name);
    const cgsize_t range[2] = {first, next - 1};
    cgns_call(cg_boco_write(file, base, zone, name.c_str(), CGNS_ENUMV(FamilySpecified), CGNS_ENUMV(PointRange), 2,
                            range, &bc),
              filename, "writing the boundary condition " + name);
    cgns_call(cg_boco_gridlocation_write(file, base, zone, bc, CGNS_ENUMV(FaceCenter)), filename,
              "writing the location of the boundary condition " + name);
    cgns_call(cg_goto(file, base, "Zone_t", zone, "ZoneBC_t", 1, "BC_t", bc, "end"), filename,
              "going to the boundary condition " + name);
    cgns_call(cg_famname_write(name.c_str()), filename, "naming the family of " + name);
  }
  closer.file = -1;
  cgns_call(cg_close(file), filename, "closing it");
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_CGNS_H
