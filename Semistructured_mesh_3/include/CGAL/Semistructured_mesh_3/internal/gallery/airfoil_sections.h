// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed 2D sections of blades, wings and nacelle walls, sampled with their
// points exactly on the analytic curves: the biconvex section (two circular
// arcs, sharp leading and trailing edges), the NACA four-digit symmetric
// thickness with a closed (sharp) trailing edge, and that thickness laid on a
// circular-arc camber line (a turbine vane), the last two sampled densely
// where they turn (round leading edges). Every section is a polygon
// listed counterclockwise starting at the trailing edge, with the leading
// edge at index `segments_per_side`.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_AIRFOIL_SECTIONS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_AIRFOIL_SECTIONS_H

#include <CGAL/number_type_basic.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

struct Section_point
{
  double x, y;
};

using Section = std::vector<Section_point>;

/// Radius of the circular arcs of a biconvex section of chord `chord` and
/// maximum thickness `thickness` (each arc rises thickness/2 over the chord).
inline double biconvex_arc_radius(double chord, double thickness)
{
  const double rise = thickness / 2;
  return (chord * chord / 4 + rise * rise) / (2 * rise);
}

/// The biconvex section, leading edge at (0,0), trailing edge at (chord,0),
/// each arc sampled at equal angles.
inline Section biconvex_section(double chord, double thickness, int segments_per_side)
{
  const double radius = biconvex_arc_radius(chord, thickness);
  const double offset = radius - thickness / 2; // arc centres at (chord/2, -+offset)
  const double half_angle = std::asin(chord / (2 * radius));
  Section s;
  for(int side = 0; side < 2; ++side) // upper from TE to LE, then lower from LE to TE
    for(int i = 0; i < segments_per_side; ++i) {
      if(side == 0 && i == 0) {
        s.push_back({chord, 0.});
        continue;
      }
      if(side == 1 && i == 0) {
        s.push_back({0., 0.});
        continue;
      }
      // angle from the arc's axis of symmetry: +half_angle at the TE
      const double t = double(i) / segments_per_side;
      const double angle = side == 0 ? half_angle * (1 - 2 * t) : -half_angle * (1 - 2 * t);
      const double x = chord / 2 + radius * std::sin(angle);
      const double y = radius * std::cos(angle) - offset;
      s.push_back({x, side == 0 ? y : -y});
    }
  return s;
}

/// Half-thickness of the NACA four-digit section at chord fraction `xi` for a
/// thickness ratio `thickness_ratio`, with the closed-trailing-edge
/// coefficient (-0.1036), so it is zero at the trailing edge.
inline double naca_half_thickness(double xi, double thickness_ratio)
{
  if(xi <= 0 || xi >= 1)
    return 0;
  return 5 * thickness_ratio *
         (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi - 0.1036 * xi * xi * xi * xi);
}

/// Chord fraction of sample `i` of `segments` on one side, clustered at both
/// edges (cosine spacing), exact 0 and 1 at the ends.
inline double cosine_spacing(int i, int segments)
{
  if(i <= 0)
    return 0;
  if(i >= segments)
    return 1;
  return 0.5 * (1 - std::cos(CGAL_PI * i / segments));
}

/// Chord fractions of `segments + 1` points from the leading edge (0) to the
/// trailing edge (1) of a side `point_at(xi)` (any curve parameterized on
/// [0, 1], in fact), spaced so that each segment
/// has about the same share of length (in chords) plus turning (in quarter
/// turns): round leading edges, however small their radius, get as many
/// points as their turning asks for, flat parts as many as their length.
/// The side is tabulated densely (cosine spacing, which resolves a square-root
/// leading edge) to choose the fractions; the points themselves are then
/// evaluated exactly on the curve by the caller.
template <class Side>
std::vector<double> balanced_chord_fractions(const Side& point_at, double chord, int segments)
{
  const int dense = 20000;
  std::vector<double> xi(dense + 1), weight(dense + 1, 0.);
  std::vector<Section_point> p(dense + 1);
  for(int k = 0; k <= dense; ++k) {
    xi[k] = cosine_spacing(k, dense);
    p[k] = point_at(xi[k]);
  }
  double previous_direction = 0;
  for(int k = 1; k <= dense; ++k) {
    const double dx = p[k].x - p[k - 1].x, dy = p[k].y - p[k - 1].y;
    const double direction = std::atan2(dy, dx);
    double turning = 0;
    if(k > 1) {
      turning = std::abs(direction - previous_direction);
      turning = std::min(turning, 2 * CGAL_PI - turning);
    }
    previous_direction = direction;
    weight[k] = weight[k - 1] + std::hypot(dx, dy) / chord + turning / (CGAL_PI / 2);
  }
  std::vector<double> fractions{0.};
  int k = 1;
  for(int i = 1; i < segments; ++i) {
    const double target = weight[dense] * i / segments;
    while(weight[k] < target)
      ++k;
    const double t = (target - weight[k - 1]) / (weight[k] - weight[k - 1]);
    fractions.push_back(xi[k - 1] + t * (xi[k] - xi[k - 1]));
  }
  fractions.push_back(1.);
  return fractions;
}

/// The symmetric NACA section of chord `chord`, leading edge at (0,0).
inline Section naca_section(double chord, double thickness_ratio, int segments_per_side)
{
  auto upper = [&](double xi) { return Section_point{chord * xi, chord * naca_half_thickness(xi, thickness_ratio)}; };
  const std::vector<double> xi = balanced_chord_fractions(upper, chord, segments_per_side);
  Section s;
  for(int i = segments_per_side; i > 0; --i) // upper, TE to LE
    s.push_back(upper(xi[i]));
  for(int i = 0; i < segments_per_side; ++i) { // lower, LE to TE
    const Section_point q = upper(xi[i]);
    s.push_back({q.x, -q.y});
  }
  return s;
}

/// The circular-arc camber line of chord 1 from (0,0) to (1,0) turning by
/// `camber_angle` (radians): centre (1/2, -radius cos(camber_angle/2)).
struct Circular_camber
{
  double camber_angle;
  double radius() const { return 0.5 / std::sin(camber_angle / 2); }
  double center_y() const { return -radius() * std::cos(camber_angle / 2); }
  /// The arc angle (from the upward vertical through the centre) of the camber
  /// point above chord fraction xi.
  double angle_at(double xi) const { return std::asin((xi - 0.5) / radius()); }
};

/// A vane section: NACA thickness laid along the normals of a circular-arc
/// camber line (chord `chord`, leading edge at (0,0), trailing edge at
/// (chord,0), camber upward).
inline Section cambered_section(double chord, double thickness_ratio, double camber_angle, int segments_per_side)
{
  const Circular_camber camber{camber_angle};
  const double radius = camber.radius(), cy = camber.center_y();
  auto point = [&](double xi, double side) -> Section_point {
    const double angle = camber.angle_at(xi);
    const double nx = std::sin(angle), ny = std::cos(angle); // unit normal of the camber line
    const double camber_x = 0.5 + radius * nx, camber_y = cy + radius * ny;
    const double t = side * naca_half_thickness(xi, thickness_ratio);
    if(xi <= 0)
      return {0., 0.};
    if(xi >= 1)
      return {chord, 0.};
    return {chord * (camber_x + t * nx), chord * (camber_y + t * ny)};
  };
  const std::vector<double> upper =
    balanced_chord_fractions([&](double xi) { return point(xi, 1); }, chord, segments_per_side);
  const std::vector<double> lower =
    balanced_chord_fractions([&](double xi) { return point(xi, -1); }, chord, segments_per_side);
  Section s;
  for(int i = segments_per_side; i > 0; --i)
    s.push_back(point(upper[i], 1));
  for(int i = 0; i < segments_per_side; ++i)
    s.push_back(point(lower[i], -1));
  return s;
}

/// `s` rotated by `angle` (radians, counterclockwise) about (cx, cy), then
/// moved by (dx, dy).
inline Section rotated_section(const Section& s, double angle, double cx, double cy, double dx, double dy)
{
  const double c = std::cos(angle), sn = std::sin(angle);
  Section out;
  for(const Section_point& p : s) {
    const double x = p.x - cx, y = p.y - cy;
    out.push_back({cx + c * x - sn * y + dx, cy + sn * x + c * y + dy});
  }
  return out;
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_AIRFOIL_SECTIONS_H
