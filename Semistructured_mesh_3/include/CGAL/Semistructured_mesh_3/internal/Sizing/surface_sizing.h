// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Target edge lengths of the surface mesh: global, per patch (by name), and
// bounded by curvature so that a chord of length h on a radius r deviates by
// about h^2 / (8 r) <= the curvature tolerance (h = sqrt(8 r tolerance)).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SURFACE_SIZING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SURFACE_SIZING_H

#include <CGAL/Semistructured_mesh_3/Sizing_defaults.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

struct Surface_sizing
{
  double target_edge_length = 0;                    ///< <= 0: a twentieth of the bounding box diagonal
  std::map<std::string, double> patch_edge_lengths; ///< by patch name, overrides the global length
  double curvature_tolerance = 0;                   ///< <= 0: no curvature bound
  /// Curvature never asks for edges shorter than the patch length times this.
  double smallest_curvature_fraction = 0.1;
};

/// What a sizing field adds to the per-patch lengths: the size at a point
/// (empty: nothing) and the number of surface vertices it is expected to make.
template <class Point_3>
struct Point_sizes
{
  std::function<double(const Point_3&)> size;
  double expected_vertices = 0;
};

/// Length from the curvature bound for curvature `kappa` (infinite where flat).
inline double curvature_edge_length(double kappa, double tolerance)
{
  return kappa > 0 && tolerance > 0 ? std::sqrt(8 * tolerance / kappa) : std::numeric_limits<double>::infinity();
}

/// The target edge length of every B-rep surface; throws `Input_error` for a
/// length that is not positive and finite or a patch name that does not exist.
template <class K>
std::vector<double> surface_edge_lengths(const Brep<K>& brep, const Surface_sizing& sizing)
{
  const double global = sizing.target_edge_length > 0 ? sizing.target_edge_length
                                                     : brep.bbox_diagonal() / Sizing_defaults::edges_per_diagonal;
  if(!std::isfinite(sizing.target_edge_length) || !std::isfinite(sizing.curvature_tolerance) ||
     sizing.curvature_tolerance < 0)
    throw Input_error("mesh_surface: target_edge_length and curvature_tolerance must be finite and not negative");
  std::vector<double> lengths(brep.number_of_surfaces(), global);
  for(const auto& [name, length] : sizing.patch_edge_lengths) {
    std::size_t found = brep.number_of_surfaces();
    for(std::size_t i = 0; i < brep.number_of_surfaces(); ++i)
      if(brep.surface(i).name == name)
        found = i;
    if(found == brep.number_of_surfaces()) {
      std::string names;
      for(const auto& s : brep.surfaces())
        names += (names.empty() ? "" : ", ") + s.name;
      throw Input_error("mesh_surface: patch_edge_lengths names patch '" + name + "', which does not exist (patches: " +
                        names + ")");
    }
    if(!(length > 0) || !std::isfinite(length))
      throw Input_error("mesh_surface: the edge length of patch '" + name + "' must be positive, not " +
                        std::to_string(length));
    lengths[found] = length;
  }
  // A thin wall whose two sides are one surface (a splitter ending in a sharp
  // trailing edge) gets edges short enough that its sides cannot cross.
  for(std::size_t i = 0; i < brep.number_of_surfaces(); ++i)
    lengths[i] = (std::min)(lengths[i], (std::max)(brep.surface(i).thin_wall_edge_length,
                                                   sizing.smallest_curvature_fraction * lengths[i]));
  if(sizing.curvature_tolerance > 0)
    for(std::size_t i = 0; i < brep.number_of_surfaces(); ++i) {
      double kappa = brep.surface(i).max_curvature;
      for(std::size_t e : brep.surface(i).edges)
        kappa = (std::max)(kappa, brep.edge(e).max_curvature);
      const double bound = curvature_edge_length(kappa, sizing.curvature_tolerance);
      lengths[i] = (std::min)(lengths[i], (std::max)(bound, sizing.smallest_curvature_fraction * lengths[i]));
    }
  return lengths;
}

/// The target length along B-rep edge `e`: the finer of its two surfaces.
template <class K>
double edge_target_length(const Brep<K>& brep, std::size_t e, const std::vector<double>& surface_lengths)
{
  double length = std::numeric_limits<double>::infinity();
  for(Patch_id s : brep.edge(e).surfaces)
    if(s >= 0)
      length = (std::min)(length, surface_lengths[std::size_t(s)]);
  return length;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SURFACE_SIZING_H
