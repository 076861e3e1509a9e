// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The last word of the pipeline on the patches (user manual, "B-rep and
// surface meshing", section "Every sheet is meshed"): every patch of the
// surface mesh is on the boundary of the finished mesh, with nearly the same
// area. A body lost on the way, or a patch whose faces went elsewhere, is a
// Meshing_error naming the patch, never a mesh that looks valid.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_BOUNDARY_PATCHES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_BOUNDARY_PATCHES_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Pipeline {

/// The share by which the area of a patch on the boundary of the finished
/// mesh may differ from its area in the surface mesh. The layers move the
/// nodes where a viscous patch meets another patch along that patch, and the
/// patches they stand on are re-triangulated around them, which changes the
/// areas by far less than this (3.5e-5 at most on the gallery cases measured
/// in the user manual); a lost body changes its patch's area by all of it.
constexpr double boundary_patch_area_tolerance = 0.01;

/// The area of each patch of `mesh` (by patch id) over its boundary
/// triangles and quadrilaterals (a quadrilateral by half the cross product of
/// its diagonals: its area when it is planar).
template <class GT>
std::vector<double> boundary_patch_areas(const Hybrid_mesh_3<GT>& mesh)
{
  std::vector<double> areas(mesh.patch_names().size(), 0.);
  const auto add = [&](Patch_id patch, const typename GT::Vector_3& twice_area) {
    if(patch >= 0 && std::size_t(patch) < areas.size())
      areas[std::size_t(patch)] += std::sqrt(CGAL::to_double(twice_area.squared_length())) / 2;
  };
  for(const auto& t : mesh.boundary_triangles()) {
    const auto &a = mesh.point(t.vertices[0]), &b = mesh.point(t.vertices[1]), &c = mesh.point(t.vertices[2]);
    add(t.patch, CGAL::cross_product(b - a, c - a));
  }
  for(const auto& q : mesh.boundary_quadrilaterals()) {
    const auto &a = mesh.point(q.vertices[0]), &b = mesh.point(q.vertices[1]), &c = mesh.point(q.vertices[2]),
               &d = mesh.point(q.vertices[3]);
    add(q.patch, CGAL::cross_product(c - a, d - b));
  }
  return areas;
}

/// Throws `Meshing_error` naming each patch of `expected` (its name and its
/// area in the surface mesh) that is not on the boundary of `mesh`, or whose
/// area there differs from the expected one by more than `tolerance` of it.
template <class GT>
void check_boundary_patches(const Hybrid_mesh_3<GT>& mesh, const std::vector<std::pair<std::string, double>>& expected,
                            double tolerance = boundary_patch_area_tolerance)
{
  const std::vector<double> areas = boundary_patch_areas(mesh);
  std::ostringstream message;
  message.precision(4);
  bool failed = false;
  for(const auto& [name, area] : expected) {
    const Patch_id id = find_patch_name(mesh.patch_names(), name);
    const double found = id >= 0 ? areas[std::size_t(id)] : 0.;
    if(std::abs(found - area) <= tolerance * area)
      continue;
    message << (failed ? "; " : "") << "patch '" << name << "' ";
    if(found == 0)
      message << "is not on the boundary of the finished mesh (its area in the surface mesh is " << area << ")";
    else
      message << "has the area " << found << " on the boundary of the finished mesh, " << area
              << " in the surface mesh (more than " << 100 * tolerance << "% apart)";
    failed = true;
  }
  if(failed)
    throw Meshing_error("the finished mesh lost surface: " + message.str());
}

} // namespace Pipeline
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_BOUNDARY_PATCHES_H
