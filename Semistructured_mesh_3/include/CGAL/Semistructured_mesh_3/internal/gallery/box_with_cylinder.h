// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A box with a circular cylinder through it from the floor to the ceiling,
// possibly leaned (its axis in the x-z plane, tilted downstream), possibly
// halved by the plane through the axis. This engine makes the paper's Fig. 4
// geometry, its leaned variant (§VII.A) and the laminar cylinder slab
// (§VII.I); the cases differ by sizes and patch names only.
//
// The cylinder wall is a structured grid: straight generators (exact on the
// cylinder), rows on the horizontal planes z = const, i.e. the ellipses
// where the planes cut the cylinder. Its lowest and highest rows are the
// footprints on the floor and the ceiling; those planar faces are triangulated
// around them (constrained Delaunay), so the surface conforms with no cutting.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_WITH_CYLINDER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_WITH_CYLINDER_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Box_with_cylinder_shape.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/triangulate_face_with_holes.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// cos and sin of an angle in degrees, exact at 90 (so the upright cylinder's
/// generators are exactly vertical).
inline std::pair<double, double> cos_sin_degrees(double degrees)
{
  if(degrees == 90)
    return {0., 1.};
  const double radians = degrees * CGAL_PI / 180;
  return {std::cos(radians), std::sin(radians)};
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_box_with_cylinder(const Box_with_cylinder& g, const std::string& case_name)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  Surface_builder<GeomTraits> b(case_name);
  const auto [cos_a, sin_a] = cos_sin_degrees(g.angle_degrees);
  const double x0 = g.x_min, x1 = g.x_min + g.length;
  const double y0 = g.half ? g.center_y : g.y_min, y1 = g.y_min + g.width;
  const double z0 = g.z_min, z1 = g.z_min + g.height;

  // Patch ids in a fixed order: the order of the case's documented names.
  const Patch_id floor = b.patch(g.floor), ceiling = b.patch(g.ceiling), inlet = b.patch(g.inlet),
                 outlet = b.patch(g.outlet);
  const Patch_id side_low = b.patch(g.half ? g.symmetry : g.side_low_y), side_high = b.patch(g.side_high_y);
  const Patch_id cylinder = b.patch(g.cylinder);

  // The cylinder: columns i (angle theta around the axis, from +x toward +y),
  // rows j (height). A point at height z above the floor on the generator of
  // angle theta is  (xc + (r cos theta + z cos a) / sin a,  yc + r sin theta,  z).
  const int columns = g.half ? std::max(2, (g.segments + 1) / 2) : g.segments; // segments in the kept angle
  const int rows = Surface_builder<GeomTraits>::segments_for(g.height / sin_a, g.axial_spacing);
  std::vector<double> cos_theta, sin_theta;
  const int points_per_row = g.half ? columns + 1 : columns;
  for(int i = 0; i < points_per_row; ++i) {
    const double theta = (g.half ? CGAL_PI : 2 * CGAL_PI) * i / columns;
    // exact zeros where the generators lie on the symmetry plane
    const bool on_plane = g.half && (i == 0 || i == columns);
    cos_theta.push_back(on_plane ? (i == 0 ? 1. : -1.) : std::cos(theta));
    sin_theta.push_back(on_plane ? 0. : std::sin(theta));
  }
  std::vector<Polyline> wall_rows;
  for(int j = 0; j <= rows; ++j) {
    const double z = (j == rows) ? g.height : g.height * j / rows;
    Polyline row;
    for(int i = 0; i < points_per_row; ++i)
      row.push_back(b.add_point(g.floor_center_x + (g.radius * cos_theta[i] + z * cos_a) / sin_a,
                                g.center_y + g.radius * sin_theta[i], j == rows ? z1 : z0 + z));
    wall_rows.push_back(row);
  }
  b.add_grid(wall_rows, !g.half, true, cylinder); // normals toward the axis: out of the fluid
  const Polyline& bottom = wall_rows.front();
  const Polyline& top = wall_rows.back();

  // Box corners c[ix][iy][iz] and the edges between them.
  std::size_t c[2][2][2];
  for(int ix = 0; ix < 2; ++ix)
    for(int iy = 0; iy < 2; ++iy)
      for(int iz = 0; iz < 2; ++iz)
        c[ix][iy][iz] = b.add_point(ix ? x1 : x0, iy ? y1 : y0, iz ? z1 : z0);
  const double h = g.plane_spacing;
  auto edge = [&](std::size_t from, std::size_t to) { return b.add_segment_with_spacing(from, to, h); };
  // along y (at x, z) and along z (at x, y): never cut by the cylinder
  Polyline y_edge[2][2], z_edge[2][2];
  for(int ix = 0; ix < 2; ++ix)
    for(int k = 0; k < 2; ++k) {
      y_edge[ix][k] = edge(c[ix][0][k], c[ix][1][k]);
      z_edge[ix][k] = edge(c[ix][k][0], c[ix][k][1]);
    }
  // along x at y = y1 (both heights), and at y = y0: whole, or in two
  // pieces on the symmetry plane, interrupted by the cylinder's footprint
  Polyline x_edge_high[2], x_edge_low[2], x_low_upstream[2], x_low_downstream[2];
  for(int k = 0; k < 2; ++k) {
    x_edge_high[k] = edge(c[0][1][k], c[1][1][k]);
    const Polyline& ring = k ? top : bottom;
    if(g.half) {
      x_low_upstream[k] = edge(c[0][0][k], ring.back());   // theta = pi: upstream end of the footprint
      x_low_downstream[k] = edge(ring.front(), c[1][0][k]); // theta = 0
    } else {
      x_edge_low[k] = edge(c[0][0][k], c[1][0][k]);
    }
  }

  const Point_3 origin(x0, y0, z0);
  const Vector_3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  const std::string where = "gallery case " + case_name;

  // floor and ceiling: the rectangle with the footprint as a hole, or (half)
  // the rectangle with the half footprint as a notch in its symmetry edge.
  for(int k = 0; k < 2; ++k) {
    const Polyline& ring = k ? top : bottom;
    const Patch_id patch = k ? ceiling : floor;
    const std::string name = k ? g.ceiling : g.floor;
    std::vector<Polyline> loops;
    if(g.half) {
      loops.push_back(join_loop({x_low_upstream[k], reversed(ring), x_low_downstream[k], y_edge[1][k],
                                 reversed(x_edge_high[k]), reversed(y_edge[0][k])},
                                where + ", " + name));
    } else {
      loops.push_back(join_loop({x_edge_low[k], y_edge[1][k], reversed(x_edge_high[k]), reversed(y_edge[0][k])},
                                where + ", " + name));
      loops.push_back(ring);
    }
    add_planar_face(b, loops, Point_3(x0, y0, k ? z1 : z0), ex, ey, h, /*reverse (normal -z)*/ k == 0, patch, name);
  }

  // inlet (x = x0) and outlet (x = x1)
  for(int ix = 0; ix < 2; ++ix) {
    const std::string name = ix ? g.outlet : g.inlet;
    const Polyline loop =
      join_loop({y_edge[ix][0], z_edge[ix][1], reversed(y_edge[ix][1]), reversed(z_edge[ix][0])}, where + ", " + name);
    add_planar_face(b, {loop}, Point_3(ix ? x1 : x0, y0, z0), ey, ez, h, /*reverse (normal -x)*/ ix == 0,
                    ix ? outlet : inlet, name);
  }

  // the high side (y = y1, normal +y) and the low side or symmetry plane (y = y0, normal -y)
  {
    const Polyline loop = join_loop({x_edge_high[0], z_edge[1][1], reversed(x_edge_high[1]), reversed(z_edge[0][1])},
                                    where + ", " + g.side_high_y);
    add_planar_face(b, {loop}, Point_3(x0, y1, z0), ex, ez, h, true, side_high, g.side_high_y);
  }
  if(!g.half) {
    const Polyline loop = join_loop({x_edge_low[0], z_edge[1][0], reversed(x_edge_low[1]), reversed(z_edge[0][0])},
                                    where + ", " + g.side_low_y);
    add_planar_face(b, {loop}, origin, ex, ez, h, false, side_low, g.side_low_y);
  } else {
    // The cylinder cuts the symmetry plane in a band between its generators
    // at theta = pi (upstream) and theta = 0: two faces remain.
    Polyline upstream_generator, downstream_generator;
    for(const Polyline& row : wall_rows) {
      upstream_generator.push_back(row.back());
      downstream_generator.push_back(row.front());
    }
    const Polyline upstream = join_loop(
      {x_low_upstream[0], upstream_generator, reversed(x_low_upstream[1]), reversed(z_edge[0][0])},
      where + ", " + g.symmetry);
    const Polyline downstream = join_loop(
      {x_low_downstream[0], z_edge[1][0], reversed(x_low_downstream[1]), reversed(downstream_generator)},
      where + ", " + g.symmetry);
    add_planar_face(b, {upstream}, origin, ex, ez, h, false, side_low, g.symmetry);
    add_planar_face(b, {downstream}, origin, ex, ez, h, false, side_low, g.symmetry);
  }
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_WITH_CYLINDER_H
