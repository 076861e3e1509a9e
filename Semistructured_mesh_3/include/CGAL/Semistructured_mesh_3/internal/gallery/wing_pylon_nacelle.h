// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `wing_pylon_nacelle`: the paper's installed nacelle (§VII.G,
// Fig. 18), half of it: a straight wing (NACA section, sharp trailing edge,
// flat tip) from the symmetry plane y = 0, a flow-through nacelle with its
// centerbody below it, and a pylon joining the two, in a farfield box.
//
// The union of the three bodies is built directly, so every vertex lies on
// the analytic surfaces and the junctions are conforming by construction:
// the pylon is a vertical extrusion of its plan-view section between the
// nacelle's outer surface and the wing's lower surface, both known in closed
// form, so its side is a structured grid whose lowest and highest rows are
// the junction curves. The wing and the nacelle wall are triangulated in
// their parameter planes (arc length around the section, span or angle)
// with the junction curve as a hole: a structured grid away from it, a
// constrained Delaunay triangulation around it. No Boolean operation (and no
// intersection point computed in floating point) is needed.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_WING_PYLON_NACELLE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_WING_PYLON_NACELLE_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_faces.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/nacelle_shape.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/surface_of_revolution.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/triangulate_face_with_holes.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case wing_pylon_nacelle_case()
{
  Gallery_case c;
  c.name = "wing_pylon_nacelle";
  c.description =
    "The installed nacelle (VII.G), half of it: a straight wing (NACA section of chord 1, leading edge x = 0, "
    "chord line z = 0, flat tip) from the symmetry plane y = 0, a flow-through nacelle with a centerbody below "
    "it (axis parallel to x) and a pylon joining them, in a farfield box; the bodies' union is conforming, every "
    "vertex on the analytic surfaces.";
  c.parameters = {{"span", 3, 1, 100, "wing half-span, from the symmetry plane to the tip"},
                  {"wing_thickness", 0.12, 0.06, 0.24, "thickness / chord of the wing section"},
                  {"nacelle_y", 1.2, 0.5, 99, "spanwise position of the nacelle axis"},
                  {"nacelle_drop", 0.45, 0.3, 2, "distance of the nacelle axis below the wing's chord line"},
                  {"nacelle_radius", 0.25, 0.1, 0.5, "mean radius of the nacelle wall"},
                  {"pylon_chord", 0.5, 0.2, 0.55, "chord of the pylon section (it starts 0.1 behind the wing's leading edge)"},
                  {"farfield", 3, 1, 100, "distance from the bodies to the farfield faces"},
                  {"resolution", 48, 12, 1000, "segments on each side of the wing section"}};
  c.viscous_patches = {"wing", "pylon", "nacelle", "centerbody"};
  c.patch_names = {"wing", "pylon", "nacelle", "centerbody", "inlet", "outlet", "symmetry", "farfield"};
  // The bodies are a tenth of the farfield box or less (the bounding box
  // default would put three edges around the wing section and layers
  // thicker than the wing): sizes for the bodies, the box coarse.
  c.edge_length = 0.5;
  c.patch_edge_lengths = {{"wing", 0.05}, {"pylon", 0.03}, {"nacelle", 0.04}, {"centerbody", 0.04},
                          {"symmetry", 0.2}};
  c.first_layer_height = 5e-4;
  return c;
}

/// A closed NACA section parameterized by the arc length of its polygon:
/// `sigma[i]` at sample i, from the trailing edge over the upper side, the
/// leading edge, the lower side, back to the trailing edge at `length()`.
/// Any parameter maps to a point exactly on the section (the chord fraction
/// is interpolated between samples, then the section is evaluated).
struct Section_parameterization
{
  double chord = 1, thickness = 0.12;
  int segments_per_side = 32;
  std::vector<double> xi;    ///< chord fraction of sample i (side: upper for i <= segments_per_side)
  std::vector<double> sigma; ///< arc length at sample i (size + 1 entries: the last is the closing TE)

  Section_parameterization(double chord_, double thickness_, int segments)
    : chord(chord_), thickness(thickness_), segments_per_side(segments)
  {
    auto upper = [&](double f) { return Section_point{chord * f, chord * naca_half_thickness(f, thickness)}; };
    const std::vector<double> fractions = balanced_chord_fractions(upper, chord, segments);
    for(int i = segments; i > 0; --i)
      xi.push_back(fractions[i]); // TE ... (upper)
    for(int i = 0; i < segments; ++i)
      xi.push_back(fractions[i]); // LE ... (lower)
    sigma.push_back(0);
    for(std::size_t i = 0; i < xi.size(); ++i) {
      const Section_point a = sample(i), b = sample((i + 1) % xi.size());
      sigma.push_back(sigma.back() + std::hypot(b.x - a.x, b.y - a.y));
    }
  }
  std::size_t size() const { return xi.size(); }
  double length() const { return sigma.back(); }
  bool upper_side(std::size_t i) const { return int(i) < segments_per_side; }
  Section_point evaluate(double f, bool upper) const
  {
    return {chord * f, (upper ? 1 : -1) * chord * naca_half_thickness(f, thickness)};
  }
  Section_point sample(std::size_t i) const { return evaluate(xi[i], upper_side(i) || i == std::size_t(segments_per_side)); }

  /// The section point at arc-length parameter s in [0, length()].
  Section_point at(double s) const
  {
    const std::size_t i = std::min<std::size_t>(
      std::upper_bound(sigma.begin(), sigma.end(), s) - sigma.begin() - 1, size() - 1);
    const double t = (s - sigma[i]) / (sigma[i + 1] - sigma[i]);
    const double f0 = xi[i], f1 = i + 1 < size() ? xi[i + 1] : 1.;
    return evaluate(f0 + t * (f1 - f0), upper_side(i));
  }
  /// The parameter of the point at chord fraction f on the upper or lower side.
  double parameter(double f, bool upper) const
  {
    const std::size_t first = upper ? 0 : std::size_t(segments_per_side), last = upper ? segments_per_side : size();
    for(std::size_t i = first; i < last; ++i) {
      const double f0 = xi[i], f1 = i + 1 < size() ? xi[i + 1] : 1.;
      if((f - f0) * (f - f1) <= 0 && f0 != f1)
        return sigma[i] + (f - f0) / (f1 - f0) * (sigma[i + 1] - sigma[i]);
    }
    return upper ? sigma[segments_per_side] : length();
  }
};

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_wing_pylon_nacelle(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  const std::string& spec = p.spec();
  const int n = p.integer("resolution");
  const double span = p["span"], wing_thickness = p["wing_thickness"], wing_chord = 1;
  const double y_n = p["nacelle_y"], z_n = -p["nacelle_drop"], farfield = p["farfield"];

  Nacelle_shape nacelle;
  nacelle.x_lead = -0.3;
  nacelle.length = 1;
  nacelle.radius = p["nacelle_radius"];
  nacelle.thickness = 0.15;
  nacelle.centerbody_radius = 0.4 * nacelle.radius;
  nacelle.centerbody_length = 1;
  nacelle.centerbody_center = 0.9;
  nacelle.check(spec);
  const double pylon_chord = p["pylon_chord"], pylon_thickness = 0.12, x_pylon = 0.1;

  auto wing_lower = [&](double x) { return -wing_chord * naca_half_thickness(x / wing_chord, wing_thickness); };
  auto nacelle_outer = [&](double x) {
    return nacelle.radius + nacelle.length * naca_half_thickness((x - nacelle.x_lead) / nacelle.length, nacelle.thickness);
  };
  // Checks: the pylon stands on the nacelle's outer wall and under the wing,
  // the nacelle clears the symmetry plane and the tip.
  if(x_pylon + pylon_chord > 0.95 * wing_chord || x_pylon + pylon_chord > nacelle.x_trail() - 0.04)
    throw Input_error("gallery specification '" + spec + "': pylon_chord " + Parameter_values::format(pylon_chord) +
                      " is too long for the wing and the nacelle");
  const double outer = nacelle.outer_radius();
  if(y_n - outer < 0.2 || y_n + outer > span - 0.2)
    throw Input_error("gallery specification '" + spec + "': the nacelle (axis at y = " + Parameter_values::format(y_n) +
                      ", outer radius " + Parameter_values::format(outer) +
                      ") must stay 0.2 away from the symmetry plane and from the wing tip at span = " +
                      Parameter_values::format(span));
  for(int i = 0; i <= 100; ++i) {
    const double x = x_pylon + pylon_chord * i / 100;
    if(wing_lower(x) - (z_n + nacelle_outer(x)) < 0.05)
      throw Input_error("gallery specification '" + spec + "': nacelle_drop " + Parameter_values::format(-z_n) +
                        " leaves no room for the pylon between the nacelle and the wing");
  }

  Surface_builder<GeomTraits> b("wing_pylon_nacelle");
  const Patch_id wing = b.patch("wing"), pylon = b.patch("pylon"), nacelle_patch = b.patch("nacelle"),
                 centerbody = b.patch("centerbody");
  for(const char* name : {"inlet", "outlet", "symmetry", "farfield"})
    b.patch(name);

  const Section_parameterization wing_section(wing_chord, wing_thickness, n);
  const double step = wing_section.length() / wing_section.size();

  // The pylon: its plan-view section (x, y), counterclockwise, extruded
  // vertically from the nacelle's outer wall to the wing's lower surface.
  Section pylon_section = naca_section(pylon_chord, pylon_thickness, std::max(8, n / 2));
  for(Section_point& q : pylon_section)
    q.x += x_pylon, q.y += y_n;
  double pylon_height = 0;
  for(const Section_point& q : pylon_section)
    pylon_height = std::max(pylon_height, wing_lower(q.x) - z_n - std::sqrt(std::pow(nacelle_outer(q.x), 2) -
                                                                            std::pow(q.y - y_n, 2)));
  const int pylon_rows = segments_for(pylon_height, 2 * step);
  std::vector<Polyline> pylon_grid;
  for(int k = 0; k <= pylon_rows; ++k) {
    Polyline row;
    for(const Section_point& q : pylon_section) {
      const double bottom = z_n + std::sqrt(std::pow(nacelle_outer(q.x), 2) - std::pow(q.y - y_n, 2));
      const double top = wing_lower(q.x);
      const double z = k == 0 ? bottom : k == pylon_rows ? top : bottom + (top - bottom) * k / pylon_rows;
      row.push_back(b.add_point(q.x, q.y, z));
    }
    pylon_grid.push_back(row);
  }
  b.add_grid(pylon_grid, true, true, pylon); // the section is counterclockwise: reverse, into the pylon

  // The wing, in its parameter plane (sigma, y): sigma = 0 and sigma = length
  // are both the trailing edge (the same vertices).
  const int span_rows = segments_for(span, 2 * step);
  auto wing_point = [&](double s, double y) {
    const Section_point q = wing_section.at(s);
    return Point_3(q.x, y, q.y);
  };
  std::vector<Polyline> wing_rows_end(2); // root and tip sections, closed loops
  Polyline trailing_edge;
  for(int j = 0; j <= span_rows; ++j) {
    const double y = j == span_rows ? span : span * j / span_rows;
    if(j == 0 || j == span_rows) {
      Polyline& loop = wing_rows_end[j == 0 ? 0 : 1];
      for(std::size_t i = 0; i < wing_section.size(); ++i) {
        const Section_point q = wing_section.sample(i);
        loop.push_back(b.add_point(q.x, y, q.y));
      }
      trailing_edge.push_back(loop.front());
    } else {
      trailing_edge.push_back(b.add_point(wing_chord, y, 0.));
    }
  }
  {
    Loop outer_loop;
    const double L = wing_section.length();
    for(std::size_t i = 0; i < wing_section.size(); ++i) // root, sigma increasing
      outer_loop.push_back({wing_rows_end[0][i], wing_section.sigma[i], 0.});
    for(int j = 0; j < span_rows; ++j) // trailing edge at sigma = L, upward
      outer_loop.push_back({trailing_edge[j], L, j == 0 ? 0. : span * j / span_rows});
    for(std::size_t i = wing_section.size(); i > 0; --i) // tip, sigma decreasing (TE at L first)
      outer_loop.push_back({i == wing_section.size() ? wing_rows_end[1][0] : wing_rows_end[1][i], i == wing_section.size() ? L : wing_section.sigma[i], span});
    for(int j = span_rows; j > 0; --j) // trailing edge at sigma = 0, downward
      outer_loop.push_back({trailing_edge[j], 0., j == span_rows ? span : span * j / span_rows});
    Loop footprint;
    for(std::size_t i : pylon_grid.back()) {
      const Point_3& q = b.point(i);
      footprint.push_back({i, wing_section.parameter(q.x() / wing_chord, false), q.y()});
    }
    std::vector<Steiner_candidate> grid;
    const double dy = span / span_rows;
    for(std::size_t i = 1; i < wing_section.size(); ++i) {
      const double ds = std::min(wing_section.sigma[i] - wing_section.sigma[i - 1],
                                 wing_section.sigma[i + 1] - wing_section.sigma[i]);
      for(int j = 1; j < span_rows; ++j)
        grid.push_back({wing_section.sigma[i], span * j / span_rows, 0.5 * std::min(ds, dy)});
    }
    add_face_with_holes(b, {outer_loop, footprint}, wing_point, grid, false, wing, "wing");
  }
  // The wing tip: the tip section, flat; out of the fluid is into the wing,
  // -y = -(e_z x e_x).
  add_planar_face(b, {wing_rows_end[1]}, Point_3(0, span, 0), Vector_3(0, 0, 1), Vector_3(1, 0, 0), 0., true, wing,
                  "wing tip");

  // The nacelle wall, in its parameter plane (sigma, R phi), phi = 0 at the
  // top (+z), cut at the bottom (phi = -+pi): both pairs of opposite sides
  // of the parameter rectangle are the same vertices.
  const Section_parameterization wall(nacelle.length, nacelle.thickness, std::max(8, n / 2));
  const int turns = std::max(16, 2 * n);
  auto nacelle_point = [&](double s, double v) {
    const Section_point q = wall.at(s);
    const double phi = v / nacelle.radius, r = nacelle.radius + q.y;
    return Point_3(nacelle.x_lead + q.x, y_n + r * std::sin(phi), z_n + r * std::cos(phi));
  };
  {
    const double L = wall.length(), R = nacelle.radius;
    // the seam meridian (phi = pi) and the trailing-edge circle
    Polyline seam, wall_trailing_edge;
    for(std::size_t i = 0; i < wall.size(); ++i) {
      const Section_point q = wall.sample(i);
      seam.push_back(b.add_point(nacelle.x_lead + q.x, y_n, z_n - (R + q.y)));
    }
    for(int k = 0; k <= turns; ++k) {
      if(k == 0 || k == turns) {
        wall_trailing_edge.push_back(seam.front());
        continue;
      }
      const double phi = -CGAL_PI + 2 * CGAL_PI * k / turns;
      wall_trailing_edge.push_back(b.add_point(nacelle.x_trail(), y_n + R * std::sin(phi), z_n + R * std::cos(phi)));
    }
    Loop outer_loop;
    for(std::size_t i = 0; i < wall.size(); ++i) // phi = -pi, sigma increasing
      outer_loop.push_back({seam[i], wall.sigma[i], -CGAL_PI * R});
    for(int k = 0; k < turns; ++k) // sigma = L, phi increasing
      outer_loop.push_back({wall_trailing_edge[k], L, R * (-CGAL_PI + 2 * CGAL_PI * k / turns)});
    for(std::size_t i = wall.size(); i > 0; --i) // phi = pi, sigma decreasing
      outer_loop.push_back({seam[i % wall.size()], i == wall.size() ? L : wall.sigma[i], CGAL_PI * R});
    for(int k = turns; k > 0; --k) // sigma = 0, phi decreasing
      outer_loop.push_back({wall_trailing_edge[k], 0., R * (-CGAL_PI + 2 * CGAL_PI * k / turns)});
    Loop footprint;
    for(std::size_t i : pylon_grid.front()) {
      const Point_3& q = b.point(i);
      const double phi = std::atan2(q.y() - y_n, q.z() - z_n);
      footprint.push_back({i, wall.parameter((q.x() - nacelle.x_lead) / nacelle.length, true), R * phi});
    }
    std::vector<Steiner_candidate> grid;
    const double dv = 2 * CGAL_PI * R / turns;
    for(std::size_t i = 1; i < wall.size(); ++i) {
      const double ds = std::min(wall.sigma[i] - wall.sigma[i - 1], wall.sigma[i + 1] - wall.sigma[i]);
      for(int k = 1; k < turns; ++k)
        grid.push_back({wall.sigma[i], R * (-CGAL_PI + 2 * CGAL_PI * k / turns), 0.5 * std::min(ds, dv)});
    }
    // (d/dsigma) x (d/dphi) is the profile's left normal: into the wall.
    add_face_with_holes(b, {outer_loop, footprint}, nacelle_point, grid, false, nacelle_patch, "nacelle");
  }
  // The centerbody, a full revolution about the nacelle axis.
  Revolution rev;
  rev.axis_y = y_n;
  rev.axis_z = z_n;
  rev.segments = turns;
  Section body = nacelle.centerbody_profile(std::max(8, n / 2));
  add_revolved_body(b, body, rev, centerbody);

  // The farfield box, its symmetry face around the wing root.
  const double x_min = nacelle.x_lead - farfield, x_max = std::max(wing_chord, nacelle.centerbody_tail()) + 1.5 * farfield;
  const double z_min = z_n - outer - farfield, z_max = farfield;
  const double spacing = std::max({x_max - x_min, span + farfield, z_max - z_min}) / 30;
  std::array<Box_face, 6> faces{Box_face{"inlet", {}},    Box_face{"outlet", {}},   Box_face{"symmetry", {}},
                                Box_face{"farfield", {}}, Box_face{"farfield", {}}, Box_face{"farfield", {}}};
  faces[2].holes = {wing_rows_end[0]};
  add_box_faces(b, {x_min, 0., z_min}, {x_max, span + farfield, z_max}, faces, spacing);
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_WING_PYLON_NACELLE_H
