// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `turbine_vane`: the paper's turbine nozzle (§VII.E, Fig. 16) as
// one passage of a linear cascade: a highly cambered vane with a round
// leading edge and a sharp trailing edge between two flat endwalls (hub and
// shroud), the passage bounded by two periodic surfaces one pitch apart that
// follow the mid-passage line (axial upstream, the camber line shifted by half
// a pitch, then straight along the exit angle).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TURBINE_VANE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TURBINE_VANE_H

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

inline Gallery_case turbine_vane_case()
{
  Gallery_case c;
  c.name = "turbine_vane";
  c.description =
    "The turbine nozzle (VII.E) as one passage of a linear cascade: a vane of NACA thickness on a circular-arc "
    "camber line (round leading edge, sharp trailing edge), its leading edge at the origin facing the axial "
    "inflow (x), between flat endwalls z = 0 (hub) and z = span (shroud); periodic surfaces one pitch apart "
    "(y) follow the mid-passage line.";
  c.parameters = {{"chord", 1, 0.01, 100, "vane chord"},
                  {"camber", 70, 5, 85, "flow turning of the camber line, degrees (exit angle = -camber)"},
                  {"thickness", 0.2, 0.04, 0.3, "maximum thickness / chord"},
                  {"pitch", 0.8, 0.1, 100, "distance between neighbouring vanes (y)"},
                  {"span", 1, 0.02, 100, "distance between the endwalls (z)"},
                  {"upstream", 0.5, 0.05, 1000, "axial distance from the inlet to the leading edge"},
                  {"downstream", 1, 0.05, 1000, "axial distance from the trailing edge to the outlet"},
                  {"resolution", 64, 8, 2000, "segments on each side of the vane section"}};
  c.viscous_patches = {"vane", "hub", "shroud"};
  c.patch_names = {"vane", "hub", "shroud", "inlet", "outlet", "periodic_lower", "periodic_upper"};
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_turbine_vane(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  const std::string& spec = p.spec();
  const int n = p.integer("resolution");
  const double chord = p["chord"], camber_angle = p["camber"] * CGAL_PI / 180, thickness = p["thickness"];
  const double pitch = p["pitch"], span = p["span"];
  const double stagger = -camber_angle / 2; // the leading edge's camber tangent is axial
  const Circular_camber camber{camber_angle};
  const double cos_g = std::cos(stagger), sin_g = std::sin(stagger);
  auto rotate = [&](double x, double y) { return Section_point{cos_g * x - sin_g * y, sin_g * x + cos_g * y}; };

  const Section section = rotated_section(cambered_section(chord, thickness, camber_angle, n), stagger, 0, 0, 0, 0);
  const Section_point trailing_edge = rotate(chord, 0);
  double x_lead = 0;
  for(const Section_point& q : section)
    x_lead = std::min(x_lead, q.x);
  const double x_in = x_lead - p["upstream"], x_out = trailing_edge.x + p["downstream"];

  // The vane must clear the periodic surfaces: at every chord station the
  // half-thickness is below the distance from the camber line to the
  // mid-passage line shifted by half a pitch (measured along the normal).
  for(int i = 0; i <= 100; ++i) {
    const double xi = i / 100.;
    // the camber tangent makes the angle -angle_at(xi) with the chord
    const double clearance = 0.5 * pitch * std::cos(-camber.angle_at(xi) + stagger);
    if(chord * naca_half_thickness(xi, thickness) >= 0.8 * clearance)
      throw Input_error("gallery specification '" + spec + "': pitch " + Parameter_values::format(pitch) +
                        " is too small for a vane of thickness " + Parameter_values::format(thickness) +
                        " turning " + Parameter_values::format(p["camber"]) + " degrees (it would touch the "
                        "periodic surfaces)");
  }

  Surface_builder<GeomTraits> b("turbine_vane");
  const Patch_id vane = b.patch("vane"), hub = b.patch("hub"), shroud = b.patch("shroud"), inlet = b.patch("inlet"),
                 outlet = b.patch("outlet"), lower = b.patch("periodic_lower"), upper = b.patch("periodic_upper");
  double section_length = 0;
  for(std::size_t i = 0; i < section.size(); ++i) {
    const Section_point &a = section[i], &c = section[(i + 1) % section.size()];
    section_length += std::hypot(c.x - a.x, c.y - a.y);
  }
  const double h = std::max(chord / 32, 2 * section_length / section.size());
  const int span_segments = Surface_builder<GeomTraits>::segments_for(span, h);
  auto z_at = [&](int j) { return j == span_segments ? span : span * j / span_segments; };

  // The vane: section rows up the span (normals into the vane: the section is
  // counterclockwise, so (d/ds) x (d/dz) points out of it; reversed).
  std::vector<Polyline> vane_rows;
  for(int j = 0; j <= span_segments; ++j) {
    Polyline row;
    for(const Section_point& q : section)
      row.push_back(b.add_point(q.x, q.y, z_at(j)));
    vane_rows.push_back(row);
  }
  b.add_grid(vane_rows, true, true, vane);

  // The lower mid-passage line, from the inlet to the outlet: axial, then the
  // camber arc shifted by -pitch/2, then straight along the exit angle.
  std::vector<Section_point> line;
  {
    const int upstream_segments = Surface_builder<GeomTraits>::segments_for(-x_in, h);
    for(int i = 0; i < upstream_segments; ++i)
      line.push_back({x_in - x_in * i / upstream_segments, -pitch / 2});
    const double arc_length = camber_angle * camber.radius() * chord;
    const int arc_segments = Surface_builder<GeomTraits>::segments_for(arc_length, h);
    for(int i = 0; i < arc_segments; ++i) {
      const double angle = -camber_angle / 2 + camber_angle * i / arc_segments;
      const Section_point q = i == 0 ? Section_point{0., 0.}
                                     : rotate(chord * (0.5 + camber.radius() * std::sin(angle)),
                                              chord * (camber.center_y() + camber.radius() * std::cos(angle)));
      line.push_back({q.x, q.y - pitch / 2});
    }
    const double exit_dx = std::cos(camber_angle), exit_dy = -std::sin(camber_angle);
    const double exit_length = (x_out - trailing_edge.x) / exit_dx;
    const int exit_segments = Surface_builder<GeomTraits>::segments_for(exit_length, h);
    for(int i = 0; i <= exit_segments; ++i) {
      const double t = i == exit_segments ? exit_length : exit_length * i / exit_segments;
      line.push_back({i == exit_segments ? x_out : trailing_edge.x + t * exit_dx,
                      trailing_edge.y + t * exit_dy - pitch / 2});
    }
  }
  // Periodic surfaces: the line (lower) and the line moved by one pitch
  // (upper), rows up the span; the vertices correspond one to one.
  std::vector<Polyline> periodic_rows[2];
  for(int s = 0; s < 2; ++s)
    for(int j = 0; j <= span_segments; ++j) {
      Polyline row;
      for(const Section_point& q : line)
        row.push_back(b.add_point(q.x, s ? q.y + pitch : q.y, z_at(j)));
      periodic_rows[s].push_back(row);
    }
  // (d/dx) x (d/dz) points to -y: out of the fluid below the lower surface.
  b.add_grid(periodic_rows[0], false, false, lower);
  b.add_grid(periodic_rows[1], false, true, upper);

  // Inlet and outlet: between the periodic surfaces' end columns.
  Polyline end_column[2][2], across[2][2]; // [inlet/outlet][lower/upper], across[inlet/outlet][hub/shroud]
  for(int e = 0; e < 2; ++e) {
    for(int s = 0; s < 2; ++s)
      for(const Polyline& row : periodic_rows[s])
        end_column[e][s].push_back(e ? row.back() : row.front());
    for(int k = 0; k < 2; ++k)
      across[e][k] = b.add_segment_with_spacing(end_column[e][0][k ? span_segments : 0],
                                                end_column[e][1][k ? span_segments : 0], h);
  }
  const std::string where = "gallery case turbine_vane";
  const Vector_3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  for(int e = 0; e < 2; ++e) {
    const Polyline loop =
      join_loop({across[e][0], end_column[e][1], reversed(across[e][1]), reversed(end_column[e][0])}, where);
    add_planar_face(b, {loop}, Point_3(e ? x_out : x_in, 0, 0), ey, ez, h, e == 0, e ? outlet : inlet,
                    e ? "outlet" : "inlet");
  }
  // Endwalls around the vane.
  for(int k = 0; k < 2; ++k) {
    const int j = k ? span_segments : 0;
    const Polyline outer =
      join_loop({periodic_rows[0][j], across[1][k], reversed(periodic_rows[1][j]), reversed(across[0][k])}, where);
    add_planar_face(b, {outer, vane_rows[j]}, Point_3(0, 0, k ? span : 0.), ex, ey, h, k == 0, k ? shroud : hub,
                    k ? "shroud" : "hub");
  }
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TURBINE_VANE_H
