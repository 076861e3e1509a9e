// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The sizing field a stage works with, from its named parameters: the
// `sizing_field` given (a Sizing_field, or any callable taken as its user
// function), completed by `target_edge_length`, `patch_edge_lengths` and
// `curvature_tolerance`; and the estimate of the cells it makes, which
// `max_cells` bounds before any meshing starts (see the user manual, "Sizing").

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SIZING_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SIZING_PARAMETERS_H

#include <CGAL/Semistructured_mesh_3/Sizing_defaults.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Sizing_estimate.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class T> struct Is_sizing_field : std::false_type
{
};
template <class K> struct Is_sizing_field<Semistructured_mesh_3::Sizing_field<K>> : std::true_type
{
};

/// The field of the named parameters `np`, bound to `brep` (gap walls: `viscous`
/// unless the field names its own). `stage` names the function in errors.
template <class K, class NamedParameters>
Semistructured_mesh_3::Sizing_field<K> sizing_field_of(const Brep<K>& brep, const NamedParameters& np,
                                                       const std::vector<std::string>& viscous,
                                                       const std::string& stage)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Semistructured_mesh_3::Sizing_field<K> field;
  using Given = std::decay_t<decltype(get_parameter(np, internal_np::sizing_field))>;
  if constexpr(Is_sizing_field<Given>::value)
    field = get_parameter(np, internal_np::sizing_field);
  else if constexpr(!std::is_same<Given, CGAL::internal_np::Param_not_found>::value) {
    const auto user = get_parameter(np, internal_np::sizing_field);
    field.user_function = [user](const typename K::Point_3& p) { return double(user(p)); };
  }
  const double target = choose_parameter(get_parameter(np, internal_np::target_edge_length), 0.0);
  if(!(target >= 0) || !std::isfinite(target))
    throw Input_error(stage + ": target_edge_length must be positive, not " + std::to_string(target));
  if(field.global_size == 0)
    field.global_size = target > 0 ? target : brep.bbox_diagonal() / Sizing_defaults::edges_per_diagonal;
  // a copy: choose_parameter() returns a reference to its default, a temporary a range-for would outlive
  const std::map<std::string, double> patch_lengths =
    choose_parameter(get_parameter(np, internal_np::patch_edge_lengths), std::map<std::string, double>());
  for(const auto& [name, length] : patch_lengths)
    field.patch_sizes.emplace(name, length); // the field's own win
  if(field.curvature_tolerance == 0)
    field.curvature_tolerance = choose_parameter(get_parameter(np, internal_np::curvature_tolerance), 0.0);
  if(!(field.curvature_tolerance >= 0) || !std::isfinite(field.curvature_tolerance))
    throw Input_error(stage + ": curvature_tolerance must be finite and not negative");
  try {
    field.bind(brep, 0, viscous);
  } catch(const Input_error& e) {
    const std::string what = e.what();
    if(what.rfind("sizing_field:", 0) == 0)
      throw Input_error(stage + ": " + what);
    throw;
  }
  return field;
}

// Sizing_estimate, estimate_sizing() and approximate_count() are public (Sizing_estimate.h).
using Semistructured_mesh_3::Sizing_estimate;
using Semistructured_mesh_3::approximate_count;
using Semistructured_mesh_3::estimate_sizing;

/// Throws `Input_error` when the estimate exceeds `max_cells`.
inline void check_cell_budget(const Sizing_estimate& e, double prisms, double max_cells, const std::string& stage)
{
  if(!(max_cells > 0))
    throw Input_error(stage + ": max_cells must be positive, not " + std::to_string(max_cells));
  const double cells = e.cells(prisms);
  if(cells > max_cells || !std::isfinite(cells))
    throw Input_error(stage + ": the sizes would make about " + approximate_count(e.surface_triangles) +
                      " surface triangles and " + approximate_count(cells) + " cells, more than the budget of " +
                      approximate_count(max_cells) + " cells (max_cells); give coarser sizes or a larger budget");
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SIZING_PARAMETERS_H
