// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `lobed_mixer`: the paper's mixer nozzle (§VII.F, Fig. 17), a
// forced mixer that merges a core and a bypass stream: inside a cylindrical
// casing (axis x), a thin splitter wall (the mixer) starts circular at the
// inlet and develops lobes, r = r_mixer + A(x) cos(lobes phi) with A growing
// smoothly to the amplitude. Like a real mixer's lobe wall it is a sheet of
// constant thickness that closes in a short wedge at the sharp trailing edge
// (a boat-tail: the thickness falls as a parabola, tangent to the constant
// part, whose two faces meet at the wedge angle); a plug on the axis (a cylinder closed by a half-spheroid
// tail) bounds the core stream. The inlet plane is split into the core and
// bypass inlets; the outlet is the casing's exit disk.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_LOBED_MIXER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_LOBED_MIXER_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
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

inline Gallery_case lobed_mixer_case()
{
  Gallery_case c;
  c.name = "lobed_mixer";
  c.description =
    "The mixer nozzle (VII.F): inside a cylindrical casing (axis x, inlet x = 0), a thin splitter wall starts "
    "circular and develops lobes (r = mixer_radius + A(x) cos(lobes phi)); the wall keeps its thickness and "
    "closes in a short wedge at a sharp trailing edge at x = mixer_length; a plug on the axis closes with a rounded tail. Inlets: core (inside the mixer) "
    "and bypass (outside).";
  c.parameters = {{"lobes", 6, 2, 32, "number of lobes"},
                  {"amplitude", 0.12, 0, 0.5, "radial amplitude of the lobes at the trailing edge"},
                  {"mixer_radius", 0.6, 0.1, 100, "mean radius of the mixer wall"},
                  {"mixer_thickness", 0.04, 0.005, 10, "thickness of the mixer wall"},
                  {"trailing_edge_wedge", 30, 5, 90, "angle in degrees between the wall's two faces at the trailing edge"},
                  {"mixer_length", 1.5, 0.1, 100, "axial length of the mixer, inlet to trailing edge"},
                  {"casing_radius", 1, 0.2, 200, "radius of the casing"},
                  {"plug_radius", 0.25, 0.01, 100, "radius of the plug"},
                  {"tail_length", 0.7, 0.01, 100, "length of the plug's tail behind the mixer's trailing edge"},
                  {"length", 3, 0.2, 1000, "axial length of the casing, inlet to outlet"},
                  {"resolution", 192, 16, 4096, "segments around the circumference"}};
  c.viscous_patches = {"mixer", "plug", "casing"};
  c.patch_names = {"inlet_core", "inlet_bypass", "outlet", "casing", "mixer", "plug"};
  return c;
}

/// The mixer wall: centre radius r(x, phi) = radius + A(x) cos(lobes phi),
/// A(x) = amplitude b(x / length), b(u) = 3u^2 - 2u^3; thickness t(x) =
/// thickness up to the wedge, then thickness - c (x - x_w)^2, which is
/// tangent to the constant part at x_w and falls to 0 at the trailing edge
/// with slope -2 tan(wedge / 2) (the faces meet at the wedge angle), over
/// `wedge_length()` = thickness / tan(wedge / 2). The two faces are at r -+ t/2.
struct Lobed_mixer_shape
{
  int lobes = 6;
  double amplitude = 0.12, radius = 0.6, thickness = 0.04, length = 1.5;
  double trailing_edge_wedge = 30 * CGAL_PI / 180; ///< radians
  double lobe_amplitude(double x) const
  {
    const double u = x / length;
    return amplitude * u * u * (3 - 2 * u);
  }
  /// Slope -t'(length) of the thickness at the trailing edge.
  double closing_slope() const { return 2 * std::tan(trailing_edge_wedge / 2); }
  /// Axial length of the closing wedge: t0 - c L_w^2 = 0 and 2 c L_w = slope.
  double wedge_length() const { return 2 * thickness / closing_slope(); }
  double wall_thickness(double x) const
  {
    if(x >= length)
      return 0.;
    const double into_wedge = x - (length - wedge_length());
    if(into_wedge <= 0)
      return thickness;
    const double c = closing_slope() / (2 * wedge_length());
    return (std::max)(0., thickness - c * into_wedge * into_wedge);
  }
  double face_radius(double x, double phi, int side) const // side -1 inner, +1 outer
  {
    return radius + lobe_amplitude(x) * std::cos(lobes * phi) + side * wall_thickness(x) / 2;
  }
  int stations(int resolution) const
  {
    return std::max(8, segments_for(length, 2.5 * 2 * CGAL_PI * radius / resolution));
  }
};

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_lobed_mixer(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  const std::string& spec = p.spec();
  Lobed_mixer_shape mixer;
  mixer.lobes = p.integer("lobes");
  mixer.amplitude = p["amplitude"];
  mixer.radius = p["mixer_radius"];
  mixer.thickness = p["mixer_thickness"];
  mixer.length = p["mixer_length"];
  mixer.trailing_edge_wedge = p["trailing_edge_wedge"] * CGAL_PI / 180;
  const double casing_radius = p["casing_radius"], plug_radius = p["plug_radius"], tail = p["tail_length"];
  const double length = p["length"];
  const int resolution = p.integer("resolution");
  const double inner_most = mixer.radius - std::max(mixer.amplitude, 0.) - mixer.thickness / 2;
  const double outer_most = mixer.radius + mixer.amplitude + mixer.thickness / 2;
  if(inner_most < 1.1 * plug_radius)
    throw Input_error("gallery specification '" + spec + "': the mixer's lobes (down to radius " +
                      Parameter_values::format(inner_most) + ") come too close to the plug of radius " +
                      Parameter_values::format(plug_radius));
  if(outer_most > 0.95 * casing_radius)
    throw Input_error("gallery specification '" + spec + "': the mixer's lobes (up to radius " +
                      Parameter_values::format(outer_most) + ") come too close to the casing of radius " +
                      Parameter_values::format(casing_radius));
  if(mixer.wedge_length() >= 0.5 * mixer.length)
    throw Input_error("gallery specification '" + spec + "': the trailing-edge wedge of " +
                      Parameter_values::format(p["trailing_edge_wedge"]) + " degrees closes the wall of thickness " +
                      Parameter_values::format(mixer.thickness) + " over " +
                      Parameter_values::format(mixer.wedge_length()) + ", more than half the mixer_length " +
                      Parameter_values::format(mixer.length));
  if(mixer.length + tail >= 0.95 * length)
    throw Input_error("gallery specification '" + spec + "': the plug's tail ends at x = " +
                      Parameter_values::format(mixer.length + tail) + ", too close to the outlet at length " +
                      Parameter_values::format(length));

  Surface_builder<GeomTraits> b("lobed_mixer");
  const Patch_id inlet_core = b.patch("inlet_core"), inlet_bypass = b.patch("inlet_bypass"),
                 outlet = b.patch("outlet"), casing = b.patch("casing"), mixer_patch = b.patch("mixer"),
                 plug = b.patch("plug");
  Revolution rev; // phi from +z toward +y
  rev.segments = resolution;
  const double step = 2 * CGAL_PI * mixer.radius / resolution;

  // The mixer's two faces: rings at stations x_j; the trailing-edge ring is shared.
  const int stations = mixer.stations(resolution);
  std::vector<Polyline> faces_rows[2]; // 0 inner, 1 outer
  Polyline trailing_edge;
  for(int k = 0; k < resolution; ++k)
    trailing_edge.push_back(b.add_point(rev.point<GeomTraits>(mixer.length, mixer.face_radius(mixer.length,
                                                                                            2 * CGAL_PI * k / resolution, 0), k)));
  for(int side = 0; side < 2; ++side) {
    for(int j = 0; j < stations; ++j) {
      const double x = mixer.length * j / stations;
      Polyline ring;
      for(int k = 0; k < resolution; ++k)
        ring.push_back(b.add_point(
          rev.point<GeomTraits>(x, mixer.face_radius(x, 2 * CGAL_PI * k / resolution, side ? 1 : -1), k)));
      faces_rows[side].push_back(ring);
    }
    faces_rows[side].push_back(trailing_edge);
    // (d/dphi) x (d/dx) = -e_r: into the wall at the outer face; reversed at the inner one.
    b.add_grid(faces_rows[side], true, side == 0, mixer_patch);
  }

  // The casing: a cylinder, exact along x, so few stations.
  std::vector<Polyline> casing_rows;
  const int casing_stations = std::max(2, segments_for(length, 20 * step));
  for(int j = 0; j <= casing_stations; ++j) {
    const double x = j == casing_stations ? length : length * j / casing_stations;
    Polyline ring;
    for(int k = 0; k < resolution; ++k)
      ring.push_back(b.add_point(rev.point<GeomTraits>(x, casing_radius, k)));
    casing_rows.push_back(ring);
  }
  b.add_grid(casing_rows, true, true, casing);

  // The plug: a cylinder up to the trailing edge, then a quarter ellipse of
  // semi-axes (tail, plug_radius) down to the axis.
  Section profile;
  const int cylinder_stations = std::max(1, segments_for(mixer.length, 20 * step));
  for(int j = 0; j < cylinder_stations; ++j)
    profile.push_back({mixer.length * j / cylinder_stations, plug_radius});
  auto tail_point = [&](double u) {
    const double angle = CGAL_PI / 2 * u;
    return Section_point{mixer.length + tail * std::sin(angle), u >= 1 ? 0. : plug_radius * std::cos(angle)};
  };
  const int tail_segments = std::max(4, segments_for(CGAL_PI / 2 * std::max(tail, plug_radius), 2 * step));
  for(double u : balanced_chord_fractions(tail_point, std::max(tail, plug_radius), tail_segments))
    profile.push_back(tail_point(u));
  std::vector<Polyline> plug_rows;
  for(std::size_t i = 0; i < profile.size(); ++i) {
    Polyline ring;
    if(i + 1 == profile.size())
      ring.push_back(b.add_point(profile[i].x, 0, 0));
    else
      for(int k = 0; k < resolution; ++k)
        ring.push_back(b.add_point(rev.point<GeomTraits>(profile[i].x, profile[i].y, k)));
    plug_rows.push_back(ring);
  }
  b.add_grid(plug_rows, true, false, plug); // (d/dphi) x (d/ds): toward the axis

  // Inlet (x = 0, normal -x) and outlet (x = length) faces.
  const Vector_3 ey(0, 1, 0), ez(0, 0, 1);
  const double spacing = 2 * step;
  add_planar_face(b, {faces_rows[0].front(), plug_rows.front()}, Point_3(0, 0, 0), ey, ez, spacing, true, inlet_core,
                  "inlet_core");
  add_planar_face(b, {casing_rows.front(), faces_rows[1].front()}, Point_3(0, 0, 0), ey, ez, spacing, true,
                  inlet_bypass, "inlet_bypass");
  add_planar_face(b, {casing_rows.back()}, Point_3(length, 0, 0), ey, ez, spacing, false, outlet, "outlet");
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_LOBED_MIXER_H
