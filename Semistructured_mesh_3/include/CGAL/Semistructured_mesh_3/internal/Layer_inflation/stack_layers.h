// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layer stacking (paper section III): node i of layer k is node i of layer
// k-1 moved by its k-th height along its normal; a junction node is then
// snapped to the closest point of the B-rep surface or edge it slides on.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_STACK_LAYERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_STACK_LAYERS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

/// The column of one node: its wall point, then the point of each layer,
/// each the one below moved by the layer's height along the normal, and for
/// a junction node snapped onto the entity it slides on.
template <class K>
std::vector<typename K::Point_3> make_column(const Brep<K>& brep, const typename K::Point_3& wall,
                                             const typename K::Vector_3& normal, double first_height,
                                             double growth_ratio, int layers, const Junction_constraint& junction)
{
  std::vector<typename K::Point_3> column;
  column.reserve(std::size_t(layers + 1));
  column.push_back(wall);
  double height = first_height;
  for(int k = 1; k <= layers; ++k, height *= growth_ratio) {
    const typename K::Point_3 moved = column.back() + normal * height;
    if(junction.kind == Junction_kind::surface)
      column.push_back(brep.closest_point_on_surface(std::size_t(junction.entity), moved));
    else if(junction.kind == Junction_kind::edge)
      column.push_back(brep.closest_point_on_edge(std::size_t(junction.entity), moved));
    else
      column.push_back(moved);
    const auto& p = column.back();
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw Meshing_error("inflate_layers: a layer point left the finite numbers (height " + std::to_string(height) +
                          ")");
  }
  return column;
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_STACK_LAYERS_H
