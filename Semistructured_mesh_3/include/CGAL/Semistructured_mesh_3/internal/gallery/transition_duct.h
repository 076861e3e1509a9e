// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `transition_duct`: the paper's gas-turbine transition duct
// (§VII.C, Fig. 13), from a circular inlet (the combustor can) to an annular
// sector at the exit (the first nozzle's inlet). Each cross-section x = t L
// blends the circle and the sector, c(s, t) = (1 - b(t)) c0(s) + b(t) c1(s)
// with b(t) = 3t^2 - 2t^3 (the duct leaves and reaches its ends straight).
// The sector's four corners become the duct's four creases, sharp at the
// exit and fading to nothing at the circular inlet; they split the wall into
// the patches wall_outer, wall_inner and wall_sides, so every crease is a
// patch boundary. The circle is cut at the directions of the exit corners
// from the exit's centre.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TRANSITION_DUCT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TRANSITION_DUCT_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/triangulate_face_with_holes.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case transition_duct_case()
{
  Gallery_case c;
  c.name = "transition_duct";
  c.description =
    "The transition duct (VII.C): from a circular inlet (x = 0, centre on the x axis) to an annular sector at "
    "the exit (x = length) around a machine axis parallel to x below it; each cross-section blends the circle "
    "and the sector. The sector's corners make four creases, patch boundaries of wall_outer, wall_inner and "
    "wall_sides.";
  c.parameters = {{"length", 3, 0.5, 1000, "duct length (x)"},
                  {"inlet_radius", 0.5, 0.05, 100, "radius of the circular inlet"},
                  {"exit_radius", 2.5, 0.5, 1000, "mean radius of the exit sector, from the machine axis"},
                  {"exit_height", 0.6, 0.05, 100, "radial height of the exit sector"},
                  {"exit_angle", 36, 5, 90, "angular width of the exit sector, degrees"},
                  {"exit_offset", -0.3, -100, 100, "z of the exit sector's mid point (the inlet centre is at z = 0)"},
                  {"resolution", 128, 16, 4096, "segments around the inlet circle"}};
  c.viscous_patches = {"wall_outer", "wall_inner", "wall_sides"};
  c.patch_names = {"inlet", "outlet", "wall_outer", "wall_inner", "wall_sides"};
  return c;
}

/// The duct's geometry: four pieces, counterclockwise in the (y, z) plane:
/// outer arc (right to left), left side (down), inner arc (left to right),
/// right side (up). Piece k runs over s in [0, 1].
struct Transition_duct_shape
{
  double length = 3, inlet_radius = 0.5, exit_radius = 2.5, exit_height = 0.6, exit_angle = 36 * CGAL_PI / 180,
         exit_offset = -0.3;

  double axis_z() const { return exit_offset - exit_radius; } // the machine axis at (y, z) = (0, axis_z)
  double radius(int side) const { return exit_radius + (side ? exit_height : -exit_height) / 2; } // 0 inner, 1 outer

  /// Exit corner c (0 outer right, 1 outer left, 2 inner left, 3 inner right).
  Section_point corner(int c) const
  {
    const double r = radius(c < 2 ? 1 : 0);
    const double angle = CGAL_PI / 2 + ((c == 1 || c == 2) ? exit_angle / 2 : -exit_angle / 2);
    return {r * std::cos(angle), axis_z() + r * std::sin(angle)};
  }
  /// Angle on the inlet circle where piece k starts: the direction of its
  /// first exit corner from the exit's mid point.
  double circle_angle(int k) const
  {
    const Section_point q = corner(k);
    double a = std::atan2(q.y - exit_offset, q.x);
    const double first = std::atan2(corner(0).y - exit_offset, corner(0).x);
    while(a < first - 1e-12)
      a += 2 * CGAL_PI;
    return k == 0 ? first : a;
  }
  double circle_end(int k) const { return k == 3 ? circle_angle(0) + 2 * CGAL_PI : circle_angle(k + 1); }

  Section_point inlet(int k, double s) const
  {
    const double a = circle_angle(k) + s * (circle_end(k) - circle_angle(k));
    return {inlet_radius * std::cos(a), inlet_radius * std::sin(a)};
  }
  Section_point exit(int k, double s) const
  {
    if(k == 0 || k == 2) { // arcs about the machine axis
      const double r = radius(k == 0 ? 1 : 0);
      const double half = exit_angle / 2;
      const double angle = CGAL_PI / 2 + (k == 0 ? -half + s * exit_angle : half - s * exit_angle);
      return {r * std::cos(angle), axis_z() + r * std::sin(angle)};
    }
    const Section_point a = corner(k), b = corner((k + 1) % 4);
    return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
  }
  static double blend(double t) { return t * t * (3 - 2 * t); }
  Section_point section(int k, double s, double t) const
  {
    const Section_point a = inlet(k, s), b = exit(k, s);
    const double w = blend(t);
    return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y)};
  }
  /// Segments of piece k for a step `spacing` (the longer of its two ends).
  int segments(int k, double spacing) const
  {
    const double circle = inlet_radius * (circle_end(k) - circle_angle(k));
    const double sector = (k == 0 || k == 2) ? radius(k == 0 ? 1 : 0) * exit_angle : exit_height;
    return std::max(2, segments_for(std::max(circle, sector), spacing));
  }
  double spacing(int resolution) const { return 2 * CGAL_PI * inlet_radius / resolution; }
  /// Stations along the duct, clustered at both ends (cosine spacing), where
  /// the wall must leave the inlet and reach the exit square to them.
  int stations(int resolution) const { return std::max(8, segments_for(length, 4 * spacing(resolution))); }
  static double station(int j, int stations) { return cosine_spacing(j, stations); }
};

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_transition_duct(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  Transition_duct_shape shape;
  shape.length = p["length"];
  shape.inlet_radius = p["inlet_radius"];
  shape.exit_radius = p["exit_radius"];
  shape.exit_height = p["exit_height"];
  shape.exit_angle = p["exit_angle"] * CGAL_PI / 180;
  shape.exit_offset = p["exit_offset"];
  if(shape.exit_height >= shape.exit_radius)
    throw Input_error("gallery specification '" + p.spec() + "': exit_height " +
                      Parameter_values::format(shape.exit_height) + " must be below exit_radius " +
                      Parameter_values::format(shape.exit_radius));
  // The corners must go around the exit's mid point in order (else the
  // blended sections would fold).
  for(int k = 0; k < 4; ++k)
    if(!(shape.circle_end(k) > shape.circle_angle(k)))
      throw Input_error("gallery specification '" + p.spec() + "': the exit sector is too wide for its height");
  const int resolution = p.integer("resolution");
  const double h = shape.spacing(resolution);
  const int stations = shape.stations(resolution);

  Surface_builder<GeomTraits> b("transition_duct");
  const Patch_id inlet = b.patch("inlet"), outlet = b.patch("outlet");
  const Patch_id outer = b.patch("wall_outer"), inner = b.patch("wall_inner"), sides = b.patch("wall_sides");
  const Patch_id piece_patch[4] = {outer, sides, inner, sides};
  // rows[j]: the closed section at station j, piece after piece; corner
  // columns are shared by the two pieces they join.
  std::vector<int> first_column(5, 0);
  for(int k = 0; k < 4; ++k)
    first_column[k + 1] = first_column[k] + shape.segments(k, h);
  std::vector<Polyline> rows;
  for(int j = 0; j <= stations; ++j) {
    const double t = shape.station(j, stations);
    const double x = j == stations ? shape.length : shape.length * t;
    Polyline row;
    for(int k = 0; k < 4; ++k) {
      const int n = shape.segments(k, h);
      for(int i = 0; i < n; ++i) {
        const Section_point q = shape.section(k, double(i) / n, t);
        row.push_back(b.add_point(x, q.x, q.y));
      }
    }
    rows.push_back(row);
  }
  // Walls: rows go downstream, columns counterclockwise in (y, z), so
  // (d/ds) x (d/dx) points out of the duct (out of the fluid).
  for(int k = 0; k < 4; ++k) {
    std::vector<Polyline> piece_rows;
    for(const Polyline& row : rows) {
      Polyline piece(row.begin() + first_column[k], row.begin() + first_column[k + 1]);
      piece.push_back(row[first_column[k + 1] % row.size()]);
      piece_rows.push_back(piece);
    }
    // add_grid's normal is (d/di) x (d/dj) with i along the section, j downstream
    b.add_grid(piece_rows, false, false, piece_patch[k]);
  }
  const Vector_3 ey(0, 1, 0), ez(0, 0, 1);
  add_planar_face(b, {rows.front()}, Point_3(0, 0, 0), ey, ez, 2 * h, true, inlet, "inlet");
  add_planar_face(b, {rows.back()}, Point_3(shape.length, 0, 0), ey, ez, 2 * h, false, outlet, "outlet");
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TRANSITION_DUCT_H
