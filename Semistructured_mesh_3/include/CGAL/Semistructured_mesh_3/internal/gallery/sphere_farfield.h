// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `sphere_farfield`: a sphere (D = 1) in a large far-field box,
// the external flow whose sizes span a factor 40: 0.05 D on the sphere graded
// at 1.2 from it up to 2 D at the far field (the case carries its grading;
// see the user manual, "Sizing").

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SPHERE_FARFIELD_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SPHERE_FARFIELD_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_faces.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/surface_of_revolution.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case sphere_farfield_case()
{
  Gallery_case c;
  c.name = "sphere_farfield";
  c.description = "A sphere of diameter 1 at the origin in the far-field box x in [-upstream, downstream], y and z "
                  "in [-half_width, half_width]; only the sphere is viscous. It carries its own sizing: 0.05 D on "
                  "the sphere graded at 1.2 from it up to 2 D, the far field's size.";
  c.parameters = {{"radius", 0.5, 0.01, 10, "sphere radius"},
                  {"upstream", 10, 1, 1000, "distance from the inlet to the centre"},
                  {"downstream", 20, 1, 1000, "distance from the centre to the outlet"},
                  {"half_width", 10, 1, 1000, "distance from the centre to the far-field sides (y and z)"},
                  {"resolution", 96, 12, 2048, "segments around the sphere (reference surface)"}};
  c.viscous_patches = {"sphere"};
  c.patch_names = {"inlet", "outlet", "farfield", "sphere"};
  c.edge_length = 2;
  c.patch_edge_lengths = {{"sphere", 0.05}};
  c.first_layer_height = 0.002;
  c.grading_ratio = 1.2;
  c.grading_from = {"sphere"};
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_sphere_farfield(const Parameter_values& p)
{
  const double r = p["radius"], upstream = p["upstream"], downstream = p["downstream"], half = p["half_width"];
  for(const char* size : {"upstream", "downstream", "half_width"})
    if(p[size] < 1.5 * r)
      throw Input_error("gallery specification '" + p.spec() + "': " + size + " = " + Parameter_values::format(p[size]) +
                        " leaves no room around the sphere of radius " + Parameter_values::format(r) +
                        " (it must be at least 1.5 radius)");
  Surface_builder<GeomTraits> b("sphere_farfield");
  for(const char* name : {"inlet", "outlet", "farfield", "sphere"})
    b.patch(name);
  const int segments = p.integer("resolution");
  // the sphere: a half circle from pole to pole revolved about the x axis, normals into it
  Section profile;
  const int meridian = std::max(4, segments / 2);
  for(int i = 0; i <= meridian; ++i) {
    const double a = CGAL_PI * (1 - double(i) / meridian); // from x = -r to x = r over the upper half
    profile.push_back({r * std::cos(a), i == 0 || i == meridian ? 0.0 : r * std::sin(a)});
  }
  Revolution rev;
  rev.segments = segments;
  add_revolved_body(b, profile, rev, b.patch("sphere"));
  const double spacing = std::max({upstream + downstream, 2 * half}) / 40;
  std::array<Box_face, 6> faces{Box_face{"inlet", {}},    Box_face{"outlet", {}},   Box_face{"farfield", {}},
                                Box_face{"farfield", {}}, Box_face{"farfield", {}}, Box_face{"farfield", {}}};
  add_box_faces(b, {-upstream, -half, -half}, {downstream, half, half}, faces, spacing);
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SPHERE_FARFIELD_H
