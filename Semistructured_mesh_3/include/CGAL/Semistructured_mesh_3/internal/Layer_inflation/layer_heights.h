// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The layer heights of each node: the layer spec of its viscous patches
// (the thinnest first layer and the smallest ratio where patches meet, so a
// junction between two patches never gets the coarser spacing); the number
// of layers of each patch from a count or from a total thickness, and of
// each node (the largest of its patches', rising toward the patches with
// more layers by one layer per ring of nodes).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_HEIGHTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_HEIGHTS_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>

#include <algorithm>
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
  if(spec.number_of_layers != 0 && (spec.number_of_layers < 1 || spec.number_of_layers > 1000))
    throw Input_error("inflate_layers: number_of_layers" + where + " must lie in [1, 1000], not " +
                      std::to_string(spec.number_of_layers));
  if(spec.total_thickness != 0 && (!(spec.total_thickness > 0) || !std::isfinite(spec.total_thickness)))
    throw Input_error("inflate_layers: total_thickness" + where + " must be positive and finite, not " +
                      std::to_string(spec.total_thickness));
  if(spec.number_of_layers != 0 && spec.total_thickness != 0)
    throw Input_error("inflate_layers: give number_of_layers or total_thickness" + where + ", not both");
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

/// The number of layers whose last height, `first_layer_height *
/// growth_ratio^(n-1)`, is closest (in ratio) to `last_height`: the layers'
/// transition rule (see the user manual, "Sizing"). A ratio of 1 keeps `count`.
inline int layers_for_last_height(const Layer_spec& spec, double last_height, int count)
{
  if(!(spec.growth_ratio > 1) || !(last_height > 0) || !std::isfinite(last_height))
    return count;
  const double n = 1 + std::log(last_height / spec.first_layer_height) / std::log(spec.growth_ratio);
  return int((std::min)(1000.0, (std::max)(1.0, std::round(n))));
}

/// The number of layers of a patch: its own count, or the one closest to its
/// total thickness, or the global count.
inline int patch_number_of_layers(const Layer_spec& spec, int global_count)
{
  if(spec.number_of_layers != 0)
    return spec.number_of_layers;
  if(spec.total_thickness != 0)
    return layers_for_thickness(spec, spec.total_thickness);
  return global_count;
}

/// The number of layers of each node: the largest of its patches'
/// (`node_layers` on input), then raised so that no node stands more than
/// one layer below a neighbour (`neighbors[i]`): a bucket sweep from the
/// highest count, O(nodes + edges). Raising rather than lowering keeps every
/// patch's own count; one layer per ring keeps each collapsed cell within
/// one layer and each top face close to its wall face's direction (a jump
/// of many layers between neighbours would tilt it, and the prism checks
/// would take the layers down there), whatever `max_layer_step` allows.
inline void ramp_node_layers(const std::vector<std::vector<std::size_t>>& neighbors, std::vector<int>& node_layers)
{
  if(node_layers.empty())
    return;
  const int top = *std::max_element(node_layers.begin(), node_layers.end());
  std::vector<std::vector<std::size_t>> bucket(std::size_t(top) + 1);
  for(std::size_t v = 0; v < node_layers.size(); ++v)
    bucket[std::size_t(node_layers[v])].push_back(v);
  for(int h = top; h >= 2; --h)
    for(std::size_t i = 0; i < bucket[std::size_t(h)].size(); ++i) {
      const std::size_t v = bucket[std::size_t(h)][i];
      if(node_layers[v] != h)
        continue; // raised since it was queued
      for(std::size_t u : neighbors[v])
        if(node_layers[u] < h - 1) {
          node_layers[u] = h - 1;
          bucket[std::size_t(h - 1)].push_back(u);
        }
    }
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
    Layer_spec& s = specs[p];
    s = spec;
    if(s.first_layer_height == 0)
      s.first_layer_height = default_spec.first_layer_height;
    if(s.growth_ratio == 0)
      s.growth_ratio = default_spec.growth_ratio;
    check_layer_spec(s, " of patch '" + name + "'");
  }
  return specs;
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_HEIGHTS_H
