// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flow-through nacelle with a centerbody shared by the gallery cases
// `half_nacelle` and `wing_pylon_nacelle`: the nacelle wall is a NACA
// section (round lip, sharp trailing edge) revolved about the nacelle axis
// at its mean radius; the centerbody is a prolate spheroid on the axis, its
// tail out of the nacelle's exit.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_NACELLE_SHAPE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_NACELLE_SHAPE_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>

#include <cmath>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

struct Nacelle_shape
{
  double x_lead = 0;              ///< the lip (leading edge) of the wall section
  double length = 1;              ///< chord of the wall section
  double radius = 0.5;            ///< the section's chord line, from the axis
  double thickness = 0.15;        ///< maximum thickness / chord of the wall section
  double centerbody_radius = 0.2; ///< the spheroid's equatorial radius
  double centerbody_length = 1;   ///< the spheroid's length along the axis
  double centerbody_center = 0.9; ///< x of its centre, from the lip

  double x_trail() const { return x_lead + length; }
  double centerbody_nose() const { return x_lead + centerbody_center - centerbody_length / 2; }
  double centerbody_tail() const { return x_lead + centerbody_center + centerbody_length / 2; }
  /// Bounds the wall from outside (the NACA half-thickness peaks near thickness / 2).
  double outer_radius() const { return radius + 0.51 * thickness * length; }

  /// The wall section in the meridian plane (x, r), counterclockwise.
  Section wall_profile(int segments_per_side) const
  {
    Section s = naca_section(length, thickness, segments_per_side);
    for(Section_point& q : s)
      q.x += x_lead, q.y += radius;
    return s;
  }

  /// The centerbody's meridian from its nose to its tail, (x, r), r = 0 exactly at both.
  Section centerbody_profile(int segments) const
  {
    const double a = centerbody_length / 2, b = centerbody_radius, xc = x_lead + centerbody_center;
    auto point = [&](double t) {
      return Section_point{xc - a * std::cos(CGAL_PI * t), (t <= 0 || t >= 1) ? 0. : b * std::sin(CGAL_PI * t)};
    };
    Section s;
    for(double t : balanced_chord_fractions(point, centerbody_length, segments))
      s.push_back(point(t));
    s.front().x = xc - a;
    s.back().x = xc + a;
    return s;
  }

  /// Checks that the centerbody stays clear of the wall (5% of the radius).
  void check(const std::string& spec) const
  {
    if(thickness * length / 2 >= 0.8 * radius)
      throw Input_error("gallery specification '" + spec + "': the nacelle wall (thickness " +
                        Parameter_values::format(thickness) + " of its length) is too thick for its radius");
    const double a = centerbody_length / 2, xc = x_lead + centerbody_center;
    for(int i = 0; i <= 200; ++i) {
      const double xi = i / 200.0, x = x_lead + xi * length;
      const double inner = radius - length * naca_half_thickness(xi, thickness);
      const double u = (x - xc) / a;
      const double body = std::abs(u) < 1 ? centerbody_radius * std::sqrt(1 - u * u) : 0;
      if(body > inner - 0.05 * radius)
        throw Input_error("gallery specification '" + spec + "': the centerbody (radius " +
                          Parameter_values::format(centerbody_radius) + ") touches the nacelle wall");
    }
  }
};

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_NACELLE_SHAPE_H
