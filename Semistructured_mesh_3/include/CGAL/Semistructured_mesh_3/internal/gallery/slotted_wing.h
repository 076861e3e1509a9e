// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `slotted_wing`: a two-element airfoil, a main element and a
// deflected flap below its trailing edge with a narrow slot between them, a
// two-dimensional flow modelled in a thin slab: close walls, both elements'
// layers facing each other across the slot.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SLOTTED_WING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SLOTTED_WING_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_faces.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case slotted_wing_case()
{
  Gallery_case c;
  c.name = "slotted_wing";
  c.description =
    "A two-element airfoil in a thin slab: a NACA 0012 main element of chord 1 (leading edge at the origin) and a NACA "
    "0012 flap of chord `flap_chord` deflected `deflection` degrees, its leading edge tucked under the main element's "
    "trailing edge with a slot `slot` wide (the least distance between the two elements); the slab's two faces are one "
    "patch `sides`; main and flap viscous (close walls).";
  c.parameters = {{"flap_chord", 0.3, 0.05, 1, "flap chord, as a fraction of the main chord"},
                  {"deflection", 20, 0, 45, "flap deflection, degrees (trailing edge down)"},
                  {"slot", 0.015, 1e-4, 0.2, "least distance between the main element and the flap"},
                  {"overlap", 0.03, -0.2, 0.2, "how far the flap's leading edge lies ahead of the main trailing edge"},
                  {"farfield", 4, 1, 1000, "distance from the wing to the inlet, top and bottom, in chords"},
                  {"thickness", 0.2, 0.001, 100, "slab thickness (z)"},
                  {"resolution", 96, 16, 2000, "segments on each side of the main element's section"}};
  c.viscous_patches = {"main", "flap"};
  c.patch_names = {"sides", "inlet", "outlet", "farfield", "main", "flap"};
  c.edge_length = 0.5;
  c.patch_edge_lengths = {{"main", 0.03}, {"flap", 0.015}};
  c.first_layer_height = 2e-4;
  return c;
}

/// The least distance between two closed polygons (vertex to segment, both ways).
inline double polygon_distance(const Section& a, const Section& b)
{
  const auto point_segment = [](const Section_point& p, const Section_point& s, const Section_point& t) {
    const double dx = t.x - s.x, dy = t.y - s.y, l = dx * dx + dy * dy;
    const double u = l > 0 ? std::max(0.0, std::min(1.0, ((p.x - s.x) * dx + (p.y - s.y) * dy) / l)) : 0;
    return std::hypot(p.x - s.x - u * dx, p.y - s.y - u * dy);
  };
  double best = std::numeric_limits<double>::infinity();
  for(int pass = 0; pass < 2; ++pass) {
    const Section &points = pass ? b : a, &edges = pass ? a : b;
    for(const Section_point& p : points)
      for(std::size_t i = 0; i < edges.size(); ++i)
        best = std::min(best, point_segment(p, edges[i], edges[(i + 1) % edges.size()]));
  }
  return best;
}

/// Whether the point lies inside the closed polygon (even-odd rule).
inline bool inside_polygon(const Section_point& p, const Section& polygon)
{
  bool inside = false;
  for(std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Section_point &a = polygon[i], &c = polygon[j];
    if((a.y > p.y) != (c.y > p.y) && p.x < (c.x - a.x) * (p.y - a.y) / (c.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_slotted_wing(const Parameter_values& p)
{
  const int n = p.integer("resolution");
  const double flap_chord = p["flap_chord"], deflection = p["deflection"] * CGAL_PI / 180, slot = p["slot"];
  const double overlap = p["overlap"], farfield = p["farfield"], thickness = p["thickness"];
  const Section main_section = naca_section(1, 0.12, n);
  const int flap_segments = std::max(8, int(std::lround(n * std::sqrt(flap_chord))));
  const Section flap_base = rotated_section(naca_section(flap_chord, 0.12, flap_segments), -deflection, 0, 0, 0, 0);
  // The flap's leading edge at x = 1 - overlap, lowered until the slot is as wide as asked (bisection on the
  // height; the distance grows as the flap goes down once it clears the main element).
  const auto flap_at = [&](double y) { return rotated_section(flap_base, 0, 0, 0, 1 - overlap, y); };
  double low = -1, high = 0;
  for(int i = 0; i < 200 && high - low > 1e-14; ++i) {
    const double mid = (low + high) / 2;
    const Section flap = flap_at(mid);
    bool overlapping = false;
    for(const Section_point& q : flap)
      overlapping = overlapping || inside_polygon(q, main_section);
    for(const Section_point& q : main_section)
      overlapping = overlapping || inside_polygon(q, flap);
    if(!overlapping && polygon_distance(main_section, flap) >= slot)
      low = mid;
    else
      high = mid;
  }
  const Section flap_section = flap_at(low);
  if(!(std::abs(polygon_distance(main_section, flap_section) - slot) <= 1e-6 * (1 + slot)))
    throw Input_error("gallery specification '" + p.spec() + "': no flap position gives a slot of " +
                      Parameter_values::format(slot) + " with overlap " + Parameter_values::format(overlap));

  Surface_builder<GeomTraits> b("slotted_wing");
  b.patch("sides"), b.patch("inlet"), b.patch("outlet"), b.patch("farfield");
  const Patch_id main = b.patch("main"), flap = b.patch("flap");
  // Each element: section rows across the slab; sections are counterclockwise, so (d/ds) x (d/dz) points out
  // of them: reversed, the normals point into the element, out of the fluid.
  std::array<Polyline, 2> holes[2];
  const Section* sections[2] = {&main_section, &flap_section};
  double spacing = std::numeric_limits<double>::infinity();
  for(int e = 0; e < 2; ++e) {
    const Section& s = *sections[e];
    double length = 0;
    for(std::size_t i = 0; i < s.size(); ++i)
      length += std::hypot(s[(i + 1) % s.size()].x - s[i].x, s[(i + 1) % s.size()].y - s[i].y);
    spacing = std::min(spacing, 2 * length / double(s.size()));
  }
  const int across = Surface_builder<GeomTraits>::segments_for(thickness, 4 * spacing);
  for(int e = 0; e < 2; ++e) {
    std::vector<Polyline> rows;
    for(int j = 0; j <= across; ++j) {
      Polyline row;
      const double z = j == across ? thickness : thickness * j / across;
      for(const Section_point& q : *sections[e])
        row.push_back(b.add_point(q.x, q.y, z));
      rows.push_back(row);
    }
    b.add_grid(rows, true, true, e == 0 ? main : flap);
    holes[e] = {{rows.front(), rows.back()}};
  }
  const double x_min = -farfield, x_max = 1 + 2 * farfield, y = farfield;
  const std::array<Box_face, 6> faces{{{"inlet", {}},
                                       {"outlet", {}},
                                       {"farfield", {}},
                                       {"farfield", {}},
                                       {"sides", {holes[0][0], holes[1][0]}},
                                       {"sides", {holes[0][1], holes[1][1]}}}};
  add_box_faces(b, {x_min, -y, 0.}, {x_max, y, thickness}, faces, std::max(thickness / 2, (x_max - x_min) / 60));
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SLOTTED_WING_H
