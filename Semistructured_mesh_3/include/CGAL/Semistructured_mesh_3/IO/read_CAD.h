// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// read_cad(): a STEP, IGES or BREP file as a validated tagged surface, its
// faces grouped into patches by the names the file gives them or by the
// user's map, with the exact CAD geometry attached. Needs the compiled
// component CGAL::Semistructured_mesh_3_CAD (built with OpenCASCADE where found).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_READ_CAD_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_READ_CAD_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/CAD_tessellation.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/validate_tagged_surface.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// The patch name of each face id (1-based) of a CAD file with `face_names`
/// (the names the file gives, "" where none): the user's groups first
/// (`options.patches`, name -> face ids), then the file's name, then
/// `face_ID`. Throws `Input_error` naming a face id that does not exist or is
/// in two groups.
inline std::vector<std::string> cad_patch_names(const std::vector<std::string>& face_names, const CAD_options& options,
                                                const std::string& source)
{
  std::vector<std::string> names(face_names.size());
  std::vector<std::string> group_of(face_names.size());
  for(const auto& [patch, ids] : options.patches) {
    if(patch.empty())
      throw Input_error(source + ": a patch map entry has an empty name");
    if(ids.empty())
      throw Input_error(source + ": patch '" + patch + "' of the patch map lists no face");
    for(int id : ids) {
      if(id < 1 || std::size_t(id) > face_names.size())
        throw Input_error(source + ": patch '" + patch + "' lists face " + std::to_string(id) + ", but the file has " +
                          std::to_string(face_names.size()) + " faces (ids 1 to " + std::to_string(face_names.size()) +
                          ")");
      std::string& group = group_of[std::size_t(id - 1)];
      if(!group.empty() && group != patch)
        throw Input_error(source + ": face " + std::to_string(id) + " is in two patches of the patch map, '" + group +
                          "' and '" + patch + "'");
      group = patch;
    }
  }
  for(std::size_t i = 0; i < face_names.size(); ++i)
    names[i] = !group_of[i].empty()       ? group_of[i]
               : !face_names[i].empty() ? face_names[i]
                                        : "face_" + std::to_string(i + 1);
  return names;
}

/// \ingroup PkgSemistructuredMesh3IO
///
/// Reads the CAD file `filename` (.step/.stp, .iges/.igs, .brep/.brp) as a
/// tagged surface: every CAD face is tessellated within
/// `options.chord_tolerance` of its surface (a fraction of the model's size)
/// and its CAD edges once, so that faces meet watertight and every CAD edge
/// between two patches is a B-rep edge exactly. Faces that share no edges (IGES)
/// are sewn first. Each face's patch is its group in `options.patches`, else
/// the name the file gives it (STEP face names, or a colour `colour_rrggbb`),
/// else `face_ID` (its 1-based index in the file). The surface is validated
/// like any tagged surface (`read_tagged_surface()`): open shells, overlapping
/// faces and non-manifold edges are refused with an `Input_error` that names the
/// triangle, its CAD face ("CAD face N"), its patch and a point.
///
/// The result carries the exact geometry (`Tagged_surface_mesh::exact_geometry()`):
/// the surface stage projects its nodes onto the CAD surfaces and curves
/// (`snap_to_exact_geometry()`). `summary`, when not null, receives what the
/// file held.
///
/// Needs the compiled component: link `CGAL::Semistructured_mesh_3_CAD`. Built
/// without OpenCASCADE, it throws an `Input_error` that says so.
template <class K = Exact_predicates_inexact_constructions_kernel>
Tagged_surface_mesh<K> read_cad(const std::string& filename, const CAD_options& options = CAD_options(),
                                const Tagged_surface_requirements& requirements = {},
                                Tagged_surface_repairs* repairs = nullptr, CAD_summary* summary = nullptr)
{
  CAD_tessellation cad = tessellate_cad_file(filename, options);
  const std::vector<std::string> names = cad_patch_names(cad.face_names, options, filename);
  Semistructured_mesh_3::IO::internal::Tagged_triangle_soup<typename K::Point_3> soup;
  soup.source = filename;
  soup.source_face_kind = "CAD face";
  soup.points.reserve(cad.points.size());
  for(const auto& p : cad.points)
    soup.add_point(p[0], p[1], p[2], "a point of the tessellation");
  // patches in the order of their first face (a face with no triangle makes none)
  for(std::size_t t = 0; t < cad.triangles.size(); ++t) {
    const int face = cad.triangle_faces[t];
    soup.triangles.push_back(cad.triangles[t]);
    soup.triangle_patches.push_back(soup.add_patch(names[std::size_t(face - 1)]));
    soup.triangle_source_faces.push_back(std::size_t(face));
  }
  // what tells the faces apart (for the ids of CAD_options::patches), before the validation can refuse them
  cad.summary.faces.assign(names.size(), CAD_summary::Face());
  for(std::size_t i = 0; i < names.size(); ++i) {
    cad.summary.faces[i].name = cad.face_names[i];
    cad.summary.faces[i].patch = names[i];
  }
  for(std::size_t t = 0; t < cad.triangles.size(); ++t) {
    CAD_summary::Face& face = cad.summary.faces[std::size_t(cad.triangle_faces[t] - 1)];
    const auto& a = cad.points[cad.triangles[t][0]];
    const auto& b = cad.points[cad.triangles[t][1]];
    const auto& c = cad.points[cad.triangles[t][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    ++face.triangles;
    face.area += area;
    for(int k = 0; k < 3; ++k)
      face.centroid[std::size_t(k)] += area * (a[std::size_t(k)] + b[std::size_t(k)] + c[std::size_t(k)]) / 3;
  }
  for(CAD_summary::Face& face : cad.summary.faces)
    if(face.area > 0)
      for(double& x : face.centroid)
        x /= face.area;
  if(summary)
    *summary = cad.summary;
  Tagged_surface_mesh<K> surface =
    Semistructured_mesh_3::IO::internal::make_validated_tagged_surface<K>(soup, requirements, repairs);
  // the faces of the surface are the triangles in their order (see make_validated_tagged_surface)
  if(surface.number_of_faces() == cad.triangles.size())
    surface.set_exact_geometry(cad.exact_geometry);
  return surface;
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_READ_CAD_H
