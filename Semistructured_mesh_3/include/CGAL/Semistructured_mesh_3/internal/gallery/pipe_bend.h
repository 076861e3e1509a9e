// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `pipe_bend`: a circular pipe turning by an angle about a bend
// centre, with straight lengths before and after the bend. Its wall is cut
// lengthwise into the half toward the bend centre (`wall_inner`, viscous by
// default) and the outer half (`wall_outer`, left inviscid): a curved
// non-viscous patch that the layers meet along two seams running the whole
// length of the pipe, where it continues the viscous wall flat. With `roll`
// the seams turn with the bend, so the strips along them lie on a torus band
// whose normal turns by the bend angle, which no plane flattens (the layout
// that makes the patch re-triangulation use a conformal chart).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_PIPE_BEND_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_PIPE_BEND_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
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

inline Gallery_case pipe_bend_case()
{
  Gallery_case c;
  c.name = "pipe_bend";
  c.description =
    "A circular pipe (radius 0.5 by default) that runs along x from the inlet, turns by an angle about a bend centre "
    "on its left (+y) and runs straight again to the outlet. The wall is cut lengthwise into the half facing the bend "
    "centre (wall_inner, viscous) and the outer half (wall_outer, inviscid): a curved patch that the layers slide on "
    "along the two seams, the whole length of the pipe.";
  c.parameters = {{"radius", 0.5, 0.01, 100, "pipe radius"},
                  {"bend_radius", 1.5, 0.02, 1000, "radius of the bend's centre line (more than the pipe radius)"},
                  {"angle", 90, 10, 180, "turning angle of the bend, degrees"},
                  {"inlet_length", 1, 0.05, 1000, "straight length before the bend"},
                  {"outlet_length", 1, 0.05, 1000, "straight length after the bend"},
                  {"roll", 0, -90, 90,
                   "the cut between the halves turned about the pipe axis, degrees: 0 puts the seams above and below "
                   "the bend plane, 90 on the inside and the outside of the bend (seams that turn with it)"},
                  {"resolution", 64, 16, 4096, "segments around the pipe"}};
  c.viscous_patches = {"wall_inner"};
  c.patch_names = {"inlet", "outlet", "wall_inner", "wall_outer"};
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_pipe_bend(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  const double r = p["radius"], bend = p["bend_radius"], angle = p["angle"] * CGAL_PI / 180;
  const double inlet_length = p["inlet_length"], outlet_length = p["outlet_length"], roll = p["roll"] * CGAL_PI / 180;
  if(bend < 1.2 * r)
    throw Input_error("gallery specification '" + p.spec() + "': bend_radius " + Parameter_values::format(bend) +
                      " must be at least 1.2 radius (" + Parameter_values::format(1.2 * r) +
                      "), or the wall would fold inside the bend");
  const int resolution = p.integer("resolution");
  const double h = 2 * CGAL_PI * r / resolution;
  // centre line: x from -inlet_length to 0, the arc about (0, bend, 0), then straight along its end tangent
  const double arc = bend * angle, total = inlet_length + arc + outlet_length;
  // frame at arc length s: tangent T, N toward the bend centre, B = T x N = z
  const auto frame = [&](double s, Point_3& centre, Vector_3& normal) {
    if(s <= inlet_length) {
      centre = Point_3(s - inlet_length, 0, 0);
      normal = Vector_3(0, 1, 0);
      return;
    }
    const double t = (std::min)(s - inlet_length, arc) / bend;
    const Vector_3 tangent(std::cos(t), std::sin(t), 0);
    normal = Vector_3(-std::sin(t), std::cos(t), 0);
    centre = Point_3(bend * std::sin(t), bend * (1 - std::cos(t)), 0);
    if(s > inlet_length + arc)
      centre = centre + tangent * (s - inlet_length - arc);
  };
  const int stations = segments_for(total, h);
  const int half = resolution / 2; // segments of each half of the section
  Surface_builder<GeomTraits> b("pipe_bend");
  const Patch_id inlet = b.patch("inlet"), outlet = b.patch("outlet");
  const Patch_id inner = b.patch("wall_inner"), outer = b.patch("wall_outer");
  // rows[j]: the closed section at station j, counterclockwise in (N, B) from phi = roll - 90 degrees: first
  // the inner half (toward N turned by roll), then the outer one; the seam columns are shared
  std::vector<Polyline> rows;
  std::vector<Point_3> centres;
  std::vector<Vector_3> normals;
  for(int j = 0; j <= stations; ++j) {
    Point_3 centre;
    Vector_3 normal;
    frame(total * j / stations, centre, normal);
    const Vector_3 binormal(0, 0, 1);
    Polyline row;
    for(int i = 0; i < 2 * half; ++i) {
      const double phi = roll - CGAL_PI / 2 + CGAL_PI * i / half;
      row.push_back(b.add_point(centre + normal * (r * std::cos(phi)) + binormal * (r * std::sin(phi))));
    }
    rows.push_back(row);
    centres.push_back(centre);
    normals.push_back(normal);
  }
  // add_grid's normal is (d/di) x (d/dj): along the section, then downstream: out of the pipe
  for(int k = 0; k < 2; ++k) {
    std::vector<Polyline> piece_rows;
    for(const Polyline& row : rows) {
      Polyline piece(row.begin() + k * half, row.begin() + (k + 1) * half);
      piece.push_back(row[std::size_t(((k + 1) * half) % (2 * half))]);
      piece_rows.push_back(piece);
    }
    b.add_grid(piece_rows, false, false, k == 0 ? inner : outer);
  }
  const Vector_3 z(0, 0, 1);
  add_planar_face(b, {rows.front()}, centres.front(), normals.front(), z, 2 * h, true, inlet, "inlet");
  add_planar_face(b, {rows.back()}, centres.back(), normals.back(), z, 2 * h, false, outlet, "outlet");
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_PIPE_BEND_H
