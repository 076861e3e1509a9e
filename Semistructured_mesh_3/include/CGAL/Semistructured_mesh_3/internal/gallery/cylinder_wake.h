// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `cylinder_wake`: the classic laminar cylinder of external
// aerodynamics, D = 1 in a far field 30 D by 20 D, as a 2D case modelled in
// 3D (a slab 0.2 D thick whose two faces are one patch `sides`). It carries
// its own sizing: 0.04 D on the cylinder graded at 1.1 up to the far field's
// size, and a wake region behind the cylinder up to x = 5 D asking 0.06 D, so
// that the wake's tetrahedra come out at 0.07 D at most (their edges are about
// 12% longer than the size asked; see the user manual, "Sizing").

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_WAKE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_WAKE_H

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

inline Gallery_case cylinder_wake_case()
{
  Gallery_case c;
  c.name = "cylinder_wake";
  c.description = "The laminar circular cylinder of external flow (D = 1): x in [-upstream, downstream], y in "
                  "[-half_height, half_height], a slab z in [0, thickness] whose two faces are the patch sides; "
                  "only the cylinder is viscous (10 layers from 0.005 D, ratio 1.15). It carries its own sizing: "
                  "0.04 D on the cylinder graded at 1.1 from it, a wake up to x = 5 D asking 0.06 D (its "
                  "tetrahedra come out at 0.07 D), the far field's size elsewhere.";
  c.parameters = {{"radius", 0.5, 0.01, 10, "cylinder radius (D = 1)"},
                  {"upstream", 10, 1, 1000, "distance from the inlet to the cylinder axis"},
                  {"downstream", 20, 1, 1000, "distance from the cylinder axis to the outlet"},
                  {"half_height", 10, 1, 1000, "distance from the axis to the top and bottom (y)"},
                  {"thickness", 0.2, 0.01, 100, "slab thickness (z)"},
                  {"resolution", 192, 24, 4096, "segments around the cylinder (reference surface)"}};
  c.viscous_patches = {"cylinder"};
  c.patch_names = {"sides", "inlet", "outlet", "bottom", "top", "cylinder"};
  c.edge_length = 0.4;
  c.patch_edge_lengths = {{"cylinder", 0.04}};
  c.first_layer_height = 0.005;
  c.growth_ratio = 1.15;
  c.grading_ratio = 1.1;
  c.grading_from = {"cylinder"};
  c.refinements = {"wake:cylinder:1,0,0,4.5:0.06"};
  return c;
}

/// The box and cylinder of the case (also what its CAD form is built from).
inline Box_with_cylinder cylinder_wake_geometry(const Parameter_values& p)
{
  Box_with_cylinder g;
  g.radius = p["radius"];
  const double upstream = p["upstream"], downstream = p["downstream"], half_height = p["half_height"];
  for(const char* size : {"upstream", "downstream", "half_height"})
    if(p[size] < 1.2 * g.radius)
      throw Input_error("gallery specification '" + p.spec() + "': " + size + " = " +
                        Parameter_values::format(p[size]) + " leaves no room around the cylinder of radius " +
                        Parameter_values::format(g.radius) + " (it must be at least 1.2 radius)");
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
  g.axial_spacing = std::min(g.plane_spacing, g.height / 2);
  g.floor = "sides";
  g.ceiling = "sides";
  g.side_low_y = "bottom";
  g.side_high_y = "top";
  g.case_name = "cylinder_wake";
  return g;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_cylinder_wake(const Parameter_values& p)
{
  const Box_with_cylinder g = cylinder_wake_geometry(p);
  return make_box_with_cylinder<GeomTraits>(g, g.case_name);
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_CYLINDER_WAKE_H
