// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `cylinder_near_floor`: a circular cylinder a small gap (0.05
// diameter by default) above a viscous floor, a two-dimensional flow modelled
// in a thin slab: close walls, the floor's layers and the cylinder's facing
// each other across the gap.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_NEAR_FLOOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_NEAR_FLOOR_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_with_cylinder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>

#include <algorithm>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case cylinder_near_floor_case()
{
  Gallery_case c;
  c.name = "cylinder_near_floor";
  c.description =
    "A circular cylinder of axis z through the origin, `gap` above the viscous floor y = -(radius + gap), in a slab "
    "x in [-upstream, downstream], z in [0, thickness] whose two faces are one patch `sides`, the top `height` above "
    "the axis; the floor and the cylinder are viscous (close walls).";
  c.parameters = {{"radius", 0.5, 0.01, 10, "cylinder radius"},
                  {"gap", 0.05, 1e-4, 100, "distance from the cylinder to the floor"},
                  {"upstream", 4, 0.1, 1000, "distance from the inlet to the cylinder axis"},
                  {"downstream", 8, 0.1, 1000, "distance from the cylinder axis to the outlet"},
                  {"height", 4, 0.1, 1000, "distance from the axis to the top"},
                  {"thickness", 0.5, 0.001, 100, "slab thickness (z)"},
                  {"resolution", 192, 24, 4096, "segments around the cylinder"}};
  c.viscous_patches = {"floor", "cylinder"};
  c.patch_names = {"sides", "inlet", "outlet", "floor", "top", "cylinder"};
  c.edge_length = 0.4;
  c.patch_edge_lengths = {{"cylinder", 0.05}, {"floor", 0.1}};
  c.first_layer_height = 5e-4;
  return c;
}

/// The box and cylinder of the case (also what its CAD form is built from).
inline Box_with_cylinder cylinder_near_floor_geometry(const Parameter_values& p)
{
  Box_with_cylinder g;
  g.radius = p["radius"];
  const double gap = p["gap"], upstream = p["upstream"], downstream = p["downstream"], height = p["height"];
  for(const char* size : {"upstream", "downstream", "height"})
    if(p[size] < 1.2 * g.radius)
      throw Input_error("gallery specification '" + p.spec() + "': " + size + " = " + Parameter_values::format(p[size]) +
                        " leaves no room around the cylinder of radius " + Parameter_values::format(g.radius) +
                        " (it must be at least 1.2 radius)");
  g.x_min = -upstream;
  g.y_min = -(g.radius + gap);
  g.z_min = 0;
  g.length = upstream + downstream;
  g.width = g.radius + gap + height;
  g.height = p["thickness"];
  g.floor_center_x = 0;
  g.center_y = 0;
  g.segments = p.integer("resolution");
  const double wall_step = 2 * CGAL_PI * g.radius / g.segments;
  g.plane_spacing = std::min(std::max(6 * wall_step, std::max(g.length, g.width) / 100), g.width / 4);
  g.axial_spacing = g.plane_spacing;
  g.floor = "sides";
  g.ceiling = "sides";
  g.side_low_y = "floor";
  g.side_high_y = "top";
  g.case_name = "cylinder_near_floor";
  return g;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_cylinder_near_floor(const Parameter_values& p)
{
  const Box_with_cylinder g = cylinder_near_floor_geometry(p);
  return make_box_with_cylinder<GeomTraits>(g, g.case_name);
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_NEAR_FLOOR_H
