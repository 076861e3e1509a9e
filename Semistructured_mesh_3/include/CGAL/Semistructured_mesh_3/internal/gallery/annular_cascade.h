// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `annular_cascade`: the paper's annular cascade of biconvex
// airfoils (§VII.B, Fig. 12), one blade passage: a sector of the annulus
// between the hub and casing cylinders (axis x), bounded by two periodic
// planes through the axis, with one radially stacked blade of biconvex section
// from hub to casing (sharp leading and trailing edges).
//
// The blade is a ruled surface of radial lines through the points of its
// section, given in the developed plane (x, r_mid * phi) at mid span, so at
// every radius its angular width is the same. Hub and casing are triangulated
// in their developed planes (x, r * phi), an isometry of the cylinder, around
// the blade's footprint; their vertices are exactly on the cylinders (up to
// rounding), and the footprint's vertices are the blade's.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_ANNULAR_CASCADE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_ANNULAR_CASCADE_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/triangulate_face_with_holes.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case annular_cascade_case()
{
  Gallery_case c;
  c.name = "annular_cascade";
  c.description =
    "The annular cascade of biconvex airfoils (VII.B): one blade passage of an annulus (axis x) between the hub "
    "and casing cylinders and two periodic planes through the axis, with a radially stacked blade of biconvex "
    "section (sharp leading and trailing edges) from hub to casing, its mid chord at x = 0.";
  c.parameters = {{"blades", 24, 4, 400, "number of blades around the annulus (the sector is 360/blades degrees)"},
                  {"hub_radius", 0.8, 0.05, 100, "hub radius"},
                  {"casing_radius", 1, 0.06, 120, "casing radius"},
                  {"chord", 0.25, 0.01, 100, "blade chord, in the developed plane at mid span"},
                  {"thickness", 0.1, 0.02, 0.3, "maximum thickness / chord of the biconvex section"},
                  {"stagger", 0, -60, 60, "angle between the chord and the axis, degrees"},
                  {"upstream", 0.4, 0.01, 1000, "axial distance from the inlet to the mid chord"},
                  {"downstream", 0.6, 0.01, 1000, "axial distance from the mid chord to the outlet"},
                  {"resolution", 48, 8, 2000, "segments on each side of the blade section"}};
  c.viscous_patches = {"blade", "hub", "casing"};
  c.patch_names = {"blade", "hub", "casing", "inlet", "outlet", "periodic_lower", "periodic_upper"};
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_annular_cascade(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  const std::string& spec = p.spec();
  const int blades = p.integer("blades"), n = p.integer("resolution");
  const double r_hub = p["hub_radius"], r_casing = p["casing_radius"], chord = p["chord"];
  const double thickness = p["thickness"] * chord, stagger = p["stagger"] * CGAL_PI / 180;
  const double x_in = -p["upstream"], x_out = p["downstream"];
  const double pitch_angle = 2 * CGAL_PI / blades, r_mid = (r_hub + r_casing) / 2;
  if(r_casing < 1.05 * r_hub)
    throw Input_error("gallery specification '" + spec + "': casing_radius " + Parameter_values::format(r_casing) +
                      " must exceed hub_radius " + Parameter_values::format(r_hub) + " by 5% at least");

  // The section, mid chord at the origin, staggered; y is r_mid * phi.
  const Section section =
    rotated_section(biconvex_section(chord, thickness, n), stagger, chord / 2, 0, -chord / 2, 0);
  double x_min = 0, x_max = 0, y_extent = 0;
  for(const Section_point& q : section) {
    x_min = std::min(x_min, q.x), x_max = std::max(x_max, q.x);
    y_extent = std::max(y_extent, std::abs(q.y));
  }
  if(x_min <= x_in + 0.05 * chord || x_max >= x_out - 0.05 * chord)
    throw Input_error("gallery specification '" + spec + "': the blade reaches x in [" + Parameter_values::format(x_min) +
                      ", " + Parameter_values::format(x_max) + "]; upstream and downstream must keep the inlet and "
                      "outlet 5% of a chord away from it");
  if(y_extent / r_mid >= 0.45 * pitch_angle)
    throw Input_error("gallery specification '" + spec + "': the blade is wider than the passage (360/" +
                      std::to_string(blades) + " degrees); use fewer blades, a shorter chord or less stagger");

  Surface_builder<GeomTraits> b("annular_cascade");
  const Patch_id blade = b.patch("blade"), hub = b.patch("hub"), casing = b.patch("casing"),
                 inlet = b.patch("inlet"), outlet = b.patch("outlet"), lower = b.patch("periodic_lower"),
                 upper = b.patch("periodic_upper");
  // (x, r, phi) -> (x, r cos phi, r sin phi); phi = 0 is the passage's middle.
  auto at = [](double x, double r, double phi) { return Point_3(x, r * std::cos(phi), r * std::sin(phi)); };

  double section_length = 0;
  for(std::size_t i = 0; i < section.size(); ++i) {
    const Section_point &a = section[i], &c = section[(i + 1) % section.size()];
    section_length += std::hypot(c.x - a.x, c.y - a.y);
  }
  const double h = std::max(2.5 * section_length / section.size(), (r_casing - r_hub) / 200);

  // Blade: rows from hub to casing; radial lines are exact on the blade.
  const int radial_segments = Surface_builder<GeomTraits>::segments_for(r_casing - r_hub, h);
  std::vector<Polyline> blade_rows;
  for(int j = 0; j <= radial_segments; ++j) {
    const double r = j == radial_segments ? r_casing : r_hub + (r_casing - r_hub) * j / radial_segments;
    Polyline row;
    for(const Section_point& q : section)
      row.push_back(b.add_point(at(q.x, r, q.y / r_mid)));
    blade_rows.push_back(row);
  }
  // Normals into the blade: the section is counterclockwise in (x, r phi) and
  // rows go outward, so (d/ds) x (d/dr) points into the section.
  b.add_grid(blade_rows, true, false, blade);

  // Sector corners and edges: k = 0 hub, 1 casing; e = 0 inlet, 1 outlet; s = 0 lower, 1 upper.
  const double radius[2] = {r_hub, r_casing}, x_end[2] = {x_in, x_out}, phi_side[2] = {-pitch_angle / 2, pitch_angle / 2};
  std::size_t corner[2][2][2];
  for(int k = 0; k < 2; ++k)
    for(int e = 0; e < 2; ++e)
      for(int s = 0; s < 2; ++s)
        corner[k][e][s] = b.add_point(at(x_end[e], radius[k], phi_side[s]));
  Polyline arc[2][2], axial[2][2], radial[2][2]; // arc[k][e]: lower to upper; axial[k][s]: inlet to outlet; radial[e][s]: hub to casing
  for(int k = 0; k < 2; ++k)
    for(int e = 0; e < 2; ++e) {
      const int segments = Surface_builder<GeomTraits>::segments_for(radius[k] * pitch_angle, h);
      arc[k][e] = {corner[k][e][0]};
      for(int i = 1; i < segments; ++i)
        arc[k][e].push_back(b.add_point(at(x_end[e], radius[k], phi_side[0] + pitch_angle * i / segments)));
      arc[k][e].push_back(corner[k][e][1]);
    }
  for(int s = 0; s < 2; ++s) {
    for(int k = 0; k < 2; ++k)
      axial[k][s] = b.add_segment_with_spacing(corner[k][0][s], corner[k][1][s], h);
    for(int e = 0; e < 2; ++e)
      radial[e][s] = b.add_segment_with_spacing(corner[0][e][s], corner[1][e][s], h);
  }

  // Hub and casing, in their developed planes (x, r phi), around the footprint.
  const std::string where = "gallery case annular_cascade";
  for(int k = 0; k < 2; ++k) {
    const double r = radius[k];
    auto developed = [&](const Polyline& line) {
      Loop loop;
      for(std::size_t v : line) {
        const Point_3& q = b.point(v);
        loop.push_back({v, q.x(), r * std::atan2(q.z(), q.y())});
      }
      return loop;
    };
    const Polyline outer = join_loop({arc[k][0], axial[k][1], reversed(arc[k][1]), reversed(axial[k][0])}, where);
    const Polyline& footprint = k ? blade_rows.back() : blade_rows.front();
    auto map = [&](double u, double v) { return at(u, r, v / r); };
    // (d/dx) x (d/d(r phi)) = -e_r: out of the fluid at the hub; reversed at the casing.
    add_face_with_holes(b, {developed(outer), developed(footprint)}, map, h, k == 1, k ? casing : hub,
                        k ? "casing" : "hub");
  }

  // Periodic planes phi = -+pitch/2, axes e_x and e_r: normal e_phi.
  for(int s = 0; s < 2; ++s) {
    const Vector_3 e_r(0, std::cos(phi_side[s]), std::sin(phi_side[s]));
    const Polyline loop = join_loop({axial[0][s], radial[1][s], reversed(axial[1][s]), reversed(radial[0][s])}, where);
    add_planar_face(b, {loop}, Point_3(0, 0, 0), Vector_3(1, 0, 0), e_r, h, s == 0, s ? upper : lower,
                    s ? "periodic_upper" : "periodic_lower");
  }
  // Inlet and outlet planes, axes e_y and e_z: normal +x.
  for(int e = 0; e < 2; ++e) {
    const Polyline loop = join_loop({arc[0][e], radial[e][1], reversed(arc[1][e]), reversed(radial[e][0])}, where);
    add_planar_face(b, {loop}, Point_3(x_end[e], 0, 0), Vector_3(0, 1, 0), Vector_3(0, 0, 1), h, e == 0,
                    e ? outlet : inlet, e ? "outlet" : "inlet");
  }
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_ANNULAR_CASCADE_H
