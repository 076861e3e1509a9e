// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery cases `box_cylinder` (the paper's Fig. 4: a box with a cylindrical
// hole, the floor and the cylinder viscous) and `leaned_cylinder` (§VII.A: the
// same with the cylinder leaned, 45 degrees and half the box by default).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_CYLINDER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_CYLINDER_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_with_cylinder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case box_cylinder_case(const std::string& name, double default_angle, double default_half)
{
  Gallery_case c;
  c.name = name;
  c.description =
    name == "box_cylinder"
      ? "A box (x = flow direction) with a circular cylinder through it from the floor to the ceiling "
        "(the paper's Fig. 4): the floor and the cylinder are viscous. angle < 90 leans it downstream, "
        "half=1 keeps the half y >= width/2 behind a symmetry plane through the axis."
      : "The paper's leaned cylinder (VII.A): the box of box_cylinder with the cylinder leaned downstream "
        "(45 degrees to the floor by default, down to 10), half of it behind a symmetry plane through the axis.";
  c.parameters = {
    {"angle", default_angle, 10, 90, "angle between the cylinder axis and the floor, degrees (90 = upright)"},
    {"radius", 0.25, 0.01, 10, "cylinder radius"},
    {"length", 4, 0.5, 200,
     "box length along x; if not given, 2.5 diameters upstream of the cylinder and 4.5 downstream of it (4 "
     "for an upright cylinder of radius 0.25)"},
    {"width", 2, 0.1, 100, "box width along y (the axis is at width/2)"},
    {"height", 1, 0.05, 100, "box height along z, floor to ceiling"},
    {"half", default_half, 0, 1, "1: keep y >= width/2 only; the side y = 0 becomes the patch symmetry"},
    {"resolution", 192, 24, 4096, "segments around the full cylinder"}};
  c.viscous_patches = {"floor", "cylinder"};
  c.patch_names = {"floor", "ceiling", "inlet", "outlet", default_half ? "symmetry" : "side_left", "side_right",
                   "cylinder"};
  return c;
}

/// The box and cylinder of the case (also what its CAD form is built from).
inline Box_with_cylinder box_cylinder_geometry(const Parameter_values& p)
{
  const std::string& name = p.gallery_case().name;
  Box_with_cylinder g;
  g.angle_degrees = p["angle"];
  g.radius = p["radius"];
  g.width = p["width"];
  g.height = p["height"];
  g.half = p.integer("half") == 1;
  g.segments = p.integer("resolution");
  const auto [cos_a, sin_a] = cos_sin_degrees(g.angle_degrees);
  const double footprint_half_length = g.radius / sin_a; // the footprints are ellipses, long along x
  const double lean_shift = g.height * cos_a / sin_a;    // ceiling footprint downstream of the floor's
  const double upstream = 5 * g.radius, downstream = 9 * g.radius;
  g.floor_center_x = upstream + footprint_half_length;
  const double cylinder_end = g.floor_center_x + lean_shift + footprint_half_length;
  g.length = p.given("length") ? p["length"] : cylinder_end + downstream;
  g.center_y = g.width / 2;
  if(g.radius > 0.45 * g.width)
    throw Input_error("gallery specification '" + p.spec() + "': radius " + Parameter_values::format(g.radius) +
                      " does not fit in width " + Parameter_values::format(g.width) +
                      " (radius must be at most 0.45 width)");
  if(g.length < cylinder_end + g.radius)
    throw Input_error("gallery specification '" + p.spec() + "': length " + Parameter_values::format(g.length) +
                      " is too short for the cylinder, which reaches x = " + Parameter_values::format(cylinder_end) +
                      " (length must be at least " + Parameter_values::format(cylinder_end + g.radius) +
                      "; leave length out to get " + Parameter_values::format(cylinder_end + downstream) + ")");
  // A fine wall, and planar faces a few wall steps coarser, but not so fine
  // that a large box makes a huge surface.
  const double wall_step = 2 * CGAL_PI * g.radius / g.segments;
  const double longest = std::max({g.length, g.width, g.height});
  g.plane_spacing = std::min(std::max(6 * wall_step, longest / 150), std::min(g.width, g.height) / 4);
  g.axial_spacing = 2 * g.plane_spacing;
  g.case_name = name;
  return g;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_box_cylinder(const Parameter_values& p)
{
  const Box_with_cylinder g = box_cylinder_geometry(p);
  return make_box_with_cylinder<GeomTraits>(g, g.case_name);
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_CYLINDER_H
