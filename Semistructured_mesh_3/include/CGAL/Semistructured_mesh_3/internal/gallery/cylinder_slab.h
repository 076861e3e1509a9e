// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `cylinder_slab`: the paper's laminar circular cylinder (§VII.I,
// Fig. 22), a two-dimensional flow modelled in three dimensions: a thin slab
// between two planes (`front`, `back`) with the cylinder through it; only the
// cylinder is viscous.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_SLAB_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_SLAB_H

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

inline Gallery_case cylinder_slab_case()
{
  Gallery_case c;
  c.name = "cylinder_slab";
  c.description = "The laminar circular cylinder (VII.I): a slab x in [-upstream, downstream], y in [-half_height, "
                  "half_height], z in [0, thickness] with a cylinder of axis z through the origin; a 2D case "
                  "modelled in 3D (front and back are the slab's faces). Only the cylinder is viscous.";
  c.parameters = {{"radius", 0.5, 0.01, 10, "cylinder radius (diameter 1: Re = 40 in the paper)"},
                  {"upstream", 5, 0.1, 1000, "distance from the inlet to the cylinder axis"},
                  {"downstream", 15, 0.1, 1000, "distance from the cylinder axis to the outlet"},
                  {"half_height", 5, 0.1, 1000, "distance from the axis to each farfield side (y)"},
                  {"thickness", 0.5, 0.001, 100, "slab thickness (z)"},
                  {"resolution", 192, 24, 4096, "segments around the cylinder"}};
  c.viscous_patches = {"cylinder"};
  c.patch_names = {"back", "front", "inlet", "outlet", "farfield", "cylinder"};
  return c;
}

/// The box and cylinder of the case (also what its CAD form is built from).
inline Box_with_cylinder cylinder_slab_geometry(const Parameter_values& p)
{
  Box_with_cylinder g;
  g.radius = p["radius"];
  const double upstream = p["upstream"], downstream = p["downstream"], half_height = p["half_height"];
  for(const char* size : {"upstream", "downstream", "half_height"})
    if(p[size] < 1.2 * g.radius)
      throw Input_error("gallery specification '" + p.spec() + "': " + size + " = " + Parameter_values::format(p[size]) +
                        " leaves no room around the cylinder of radius " + Parameter_values::format(g.radius) +
                        " (it must be at least 1.2 radius)");
  g.x_min = -upstream;
  g.y_min = -half_height;
  g.z_min = 0;
  g.length = upstream + downstream;
  g.width = 2 * half_height;
  g.height = p["thickness"];
  g.floor_center_x = 0;
  g.center_y = 0;
  g.segments = p.integer("resolution");
  const double wall_step = 2 * CGAL_PI * g.radius / g.segments;
  g.plane_spacing = std::min(std::max(6 * wall_step, std::max(g.length, g.width) / 100), g.width / 4);
  g.axial_spacing = g.plane_spacing;
  g.floor = "back";
  g.ceiling = "front";
  g.side_low_y = g.side_high_y = "farfield";
  g.case_name = "cylinder_slab";
  return g;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_cylinder_slab(const Parameter_values& p)
{
  const Box_with_cylinder g = cylinder_slab_geometry(p);
  return make_box_with_cylinder<GeomTraits>(g, g.case_name);
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_SLAB_H
