// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `two_spheres`: two viscous spheres side by side along x with a
// narrow gap between them (1 % of their radius by default), in a box: close
// walls, whose gap must be meshed on both sides and get layers on both.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TWO_SPHERES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TWO_SPHERES_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_faces.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/surface_of_revolution.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case two_spheres_case()
{
  Gallery_case c;
  c.name = "two_spheres";
  c.description =
    "Two spheres side by side along x (centres at -(radius + gap/2) and +(radius + gap/2)), a gap of 1% of their "
    "radius between them, in a box `farfield` diameters from them on every side; both spheres viscous (close walls: "
    "the gap is meshed on both sides and gets layers on both).";
  c.parameters = {{"radius", 0.5, 0.01, 100, "sphere radius"},
                  {"gap", 0.005, 1e-5, 100, "distance between the spheres' closest points"},
                  {"farfield", 1.5, 0.5, 100, "distance from the spheres to the box faces, in diameters"},
                  {"resolution", 96, 16, 2048, "segments around each sphere"}};
  c.viscous_patches = {"sphere1", "sphere2"};
  c.patch_names = {"inlet", "outlet", "farfield", "sphere1", "sphere2"};
  c.edge_length = 0.25;
  c.patch_edge_lengths = {{"sphere1", 0.06}, {"sphere2", 0.06}};
  c.first_layer_height = 5e-4;
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_two_spheres(const Parameter_values& p)
{
  const double r = p["radius"], gap = p["gap"], farfield = p["farfield"] * 2 * r;
  const int resolution = p.integer("resolution");
  Surface_builder<GeomTraits> b("two_spheres");
  const Patch_id inlet = b.patch("inlet"), outlet = b.patch("outlet"), far = b.patch("farfield");
  (void)inlet, (void)outlet, (void)far;
  const Patch_id spheres[2] = {b.patch("sphere1"), b.patch("sphere2")};
  Revolution rev; // about the x axis: the gap is between the two facing poles
  rev.segments = resolution;
  const int meridian = std::max(8, resolution / 2);
  for(int s = 0; s < 2; ++s) {
    const double centre = (s == 0 ? -1 : 1) * (r + gap / 2);
    Section profile; // from the pole at centre - r to the pole at centre + r
    for(int i = 0; i <= meridian; ++i) {
      const double theta = CGAL_PI * i / meridian;
      profile.push_back({i == meridian ? centre + r : centre - r * std::cos(theta), i == meridian ? 0 : r * std::sin(theta)});
    }
    profile.front().y = 0;
    add_revolved_body(b, profile, rev, spheres[s]);
  }
  const double half_x = 2 * r + gap / 2 + farfield, half_yz = r + farfield;
  const std::array<Box_face, 6> faces{{{"inlet", {}},
                                       {"outlet", {}},
                                       {"farfield", {}},
                                       {"farfield", {}},
                                       {"farfield", {}},
                                       {"farfield", {}}}};
  add_box_faces(b, {-half_x, -half_yz, -half_yz}, {half_x, half_yz, half_yz}, faces,
                std::max(2 * CGAL_PI * r / resolution * 4, half_x / 20));
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TWO_SPHERES_H
