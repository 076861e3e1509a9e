// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed 2D sections of blades, wings and nacelle walls, sampled with their
// points exactly on the analytic curves: the biconvex section (two circular
// arcs, sharp leading and trailing edges), the NACA four-digit symmetric
// thickness with a closed (sharp) trailing edge, and that thickness laid on a
// circular-arc camber line (a turbine vane). Every section is a polygon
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

/// The symmetric NACA section of chord `chord`, leading edge at (0,0).
inline Section naca_section(double chord, double thickness_ratio, int segments_per_side)
{
  Section s;
  for(int i = 0; i < segments_per_side; ++i) { // upper, TE to LE
    const double xi = cosine_spacing(segments_per_side - i, segments_per_side);
    s.push_back({chord * xi, chord * naca_half_thickness(xi, thickness_ratio)});
  }
  for(int i = 0; i < segments_per_side; ++i) { // lower, LE to TE
    const double xi = cosine_spacing(i, segments_per_side);
    s.push_back({chord * xi, -chord * naca_half_thickness(xi, thickness_ratio)});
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
  Section s;
  for(int i = 0; i < segments_per_side; ++i)
    s.push_back(point(cosine_spacing(segments_per_side - i, segments_per_side), 1));
  for(int i = 0; i < segments_per_side; ++i)
    s.push_back(point(cosine_spacing(i, segments_per_side), -1));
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
