// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The layer heights of each node: the layer spec of its viscous patches
// (the thinnest first layer and the smallest ratio where patches meet, so a
// junction between two patches never gets the coarser spacing), and the
// number of layers from a count or from a total thickness.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_HEIGHTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_HEIGHTS_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

inline void check_layer_spec(const Layer_spec& spec, const std::string& where)
{
  if(!(spec.first_layer_height > 0) || !std::isfinite(spec.first_layer_height))
    throw Input_error("inflate_layers: first_layer_height" + where + " must be positive and finite, not " +
                      std::to_string(spec.first_layer_height));
  if(!(spec.growth_ratio >= 1 && spec.growth_ratio <= 5))
    throw Input_error("inflate_layers: growth_ratio" + where + " must lie in [1, 5], not " +
                      std::to_string(spec.growth_ratio));
}

/// Sum of the heights of `layers` layers.
inline double stack_height(const Layer_spec& spec, int layers)
{
  double total = 0, height = spec.first_layer_height;
  for(int k = 0; k < layers; ++k, height *= spec.growth_ratio)
    total += height;
  return total;
}

/// The number of layers whose total height is closest to `total_thickness`.
inline int layers_for_thickness(const Layer_spec& spec, double total_thickness)
{
  if(!(total_thickness > 0) || !std::isfinite(total_thickness))
    throw Input_error("inflate_layers: total_thickness must be positive and finite, not " +
                      std::to_string(total_thickness));
  int best = 1;
  double best_gap = std::abs(stack_height(spec, 1) - total_thickness);
  for(int n = 2; n <= 1000; ++n) {
    const double gap = std::abs(stack_height(spec, n) - total_thickness);
    if(gap < best_gap) {
      best = n;
      best_gap = gap;
    }
    if(stack_height(spec, n) > total_thickness)
      break;
  }
  return best;
}

/// The spec of each patch id (unset entries for patches that are not viscous).
inline std::vector<Layer_spec> patch_specs(const std::vector<std::string>& names, const std::vector<bool>& viscous,
                                           const Layer_spec& default_spec,
                                           const std::map<std::string, Layer_spec>& per_patch)
{
  std::vector<Layer_spec> specs(names.size(), default_spec);
  for(const auto& [name, spec] : per_patch) {
    std::size_t p = 0;
    while(p < names.size() && names[p] != name)
      ++p;
    if(p == names.size())
      throw Input_error("inflate_layers: patch_layer_specs names the patch '" + name + "', which does not exist");
    if(!viscous[p])
      throw Input_error("inflate_layers: patch_layer_specs names the patch '" + name + "', which is not viscous");
    check_layer_spec(spec, " of patch '" + name + "'");
    specs[p] = spec;
  }
  return specs;
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_HEIGHTS_H
