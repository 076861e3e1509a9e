// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `half_nacelle`: the paper's nacelle with a centerbody
// (§VII.D, Fig. 15), halved by its symmetry plane: a flow-through nacelle
// (axis x) and its centerbody in a farfield box y >= 0. The symmetry plane
// y = 0 is cut by the wall's two meridian sections and the centerbody's.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_HALF_NACELLE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_HALF_NACELLE_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_faces.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/nacelle_shape.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/surface_of_revolution.h>

#include <algorithm>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case half_nacelle_case()
{
  Gallery_case c;
  c.name = "half_nacelle";
  c.description =
    "The nacelle with a centerbody (VII.D), half of it: a flow-through nacelle of axis x (a NACA wall section "
    "revolved at its mean radius: round lip, sharp trailing edge, lip at x = 0) and a spheroidal centerbody "
    "whose tail leaves the exit, in the box y >= 0, |z| <= farfield behind the symmetry plane y = 0.";
  c.parameters = {{"length", 1, 0.05, 100, "nacelle length (chord of the wall section)"},
                  {"radius", 0.5, 0.05, 100, "mean radius of the nacelle wall"},
                  {"thickness", 0.15, 0.04, 0.3, "wall thickness / nacelle length (NACA section)"},
                  {"centerbody_radius", 0.2, 0.01, 100, "equatorial radius of the spheroidal centerbody"},
                  {"centerbody_length", 1, 0.05, 100, "length of the centerbody"},
                  {"centerbody_center", 0.9, -100, 100, "x of the centerbody's centre"},
                  {"farfield", 2, 0.1, 1000, "distance from the axis to the farfield planes y and z"},
                  {"upstream", 2, 0.05, 1000, "distance from the inlet to the lip"},
                  {"downstream", 3, 0.05, 1000, "distance from the nacelle's trailing edge to the outlet"},
                  {"resolution", 128, 16, 4096, "segments around the full circumference"}};
  c.viscous_patches = {"nacelle", "centerbody"};
  c.patch_names = {"nacelle", "centerbody", "inlet", "outlet", "symmetry", "farfield"};
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_half_nacelle(const Parameter_values& p)
{
  const std::string& spec = p.spec();
  Nacelle_shape shape;
  shape.length = p["length"];
  shape.radius = p["radius"];
  shape.thickness = p["thickness"];
  shape.centerbody_radius = p["centerbody_radius"];
  shape.centerbody_length = p["centerbody_length"];
  shape.centerbody_center = p["centerbody_center"];
  shape.check(spec);
  const double farfield = p["farfield"];
  const double x_in = std::min(shape.x_lead, shape.centerbody_nose()) - p["upstream"];
  const double x_out = std::max(shape.x_trail(), shape.centerbody_tail()) + p["downstream"];
  if(farfield < 1.2 * shape.outer_radius())
    throw Input_error("gallery specification '" + spec + "': farfield " + Parameter_values::format(farfield) +
                      " is too close to the nacelle (its outer radius is " +
                      Parameter_values::format(shape.outer_radius()) + ")");
  const int resolution = p.integer("resolution");

  Surface_builder<GeomTraits> b("half_nacelle");
  const Patch_id nacelle = b.patch("nacelle"), centerbody = b.patch("centerbody");
  for(const char* name : {"inlet", "outlet", "symmetry", "farfield"})
    b.patch(name);
  Revolution rev;
  rev.half = true;
  rev.segments = std::max(2, resolution / 2);
  const std::vector<Polyline> wall = add_revolved_loop(b, shape.wall_profile(std::max(4, resolution / 2)), rev, nacelle);
  const std::vector<Polyline> body = add_revolved_body(b, shape.centerbody_profile(std::max(4, resolution / 2)), rev,
                                                       centerbody);

  // Box: the planar faces several wall steps coarser than the wall.
  const double spacing = std::max({x_out - x_in, 2 * farfield}) / 60;
  std::array<Box_face, 6> faces{Box_face{"inlet", {}},    Box_face{"outlet", {}},   Box_face{"symmetry", {}},
                                Box_face{"farfield", {}}, Box_face{"farfield", {}}, Box_face{"farfield", {}}};
  faces[2].holes = {wall.front(), wall.back(), body_meridian_loop(body)};
  add_box_faces(b, {x_in, 0., -farfield}, {x_out, farfield, farfield}, faces, spacing);
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_HALF_NACELLE_H
