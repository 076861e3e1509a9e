// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The six faces of an axis-aligned box bounding a fluid domain (outward
// normals), each with the holes the bodies cut into it (e.g. a symmetry
// plane around a wing root), triangulated with their edges shared.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_FACES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_FACES_H

#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/triangulate_face_with_holes.h>

#include <array>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// One face of the box: its patch name and the holes in it.
struct Box_face
{
  std::string patch;
  std::vector<Polyline> holes;
};

/// Adds the faces of the box [low, high] in the order x_min, x_max, y_min,
/// y_max, z_min, z_max (`faces[2 * axis + side]`); edges and faces are sampled
/// with step `spacing`. Patches must exist in `builder` already (ids are taken
/// by name).
template <class GeomTraits>
void add_box_faces(Surface_builder<GeomTraits>& b, const std::array<double, 3>& low, const std::array<double, 3>& high,
                   const std::array<Box_face, 6>& faces, double spacing)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  std::size_t corner[2][2][2];
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 2; ++j)
      for(int k = 0; k < 2; ++k)
        corner[i][j][k] = b.add_point(i ? high[0] : low[0], j ? high[1] : low[1], k ? high[2] : low[2]);
  auto corner_at = [&](std::array<int, 3> side) { return corner[side[0]][side[1]][side[2]]; };
  // edge[a][i][j]: along axis a, at side i of axis (a+1)%3 and side j of axis (a+2)%3
  Polyline edge[3][2][2];
  for(int a = 0; a < 3; ++a)
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j) {
        std::array<int, 3> from{}, to{};
        from[(a + 1) % 3] = to[(a + 1) % 3] = i;
        from[(a + 2) % 3] = to[(a + 2) % 3] = j;
        from[a] = 0, to[a] = 1;
        edge[a][i][j] = b.add_segment_with_spacing(corner_at(from), corner_at(to), spacing);
      }
  const Vector_3 axis[3] = {Vector_3(1, 0, 0), Vector_3(0, 1, 0), Vector_3(0, 0, 1)};
  for(int a = 0; a < 3; ++a)
    for(int s = 0; s < 2; ++s) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      // Loop in (u, v): along u at v = 0, along v at u = 1, back along u at
      // v = 1, back along v at u = 0. Edge along u is indexed (v side, a side),
      // edge along v is indexed (a side, u side).
      const Polyline loop = join_loop({edge[u][0][s], edge[v][s][1], reversed(edge[u][1][s]), reversed(edge[v][s][0])},
                                      "gallery case " + b.case_name() + ", box face " + faces[2 * a + s].patch);
      std::vector<Polyline> loops{loop};
      loops.insert(loops.end(), faces[2 * a + s].holes.begin(), faces[2 * a + s].holes.end());
      std::array<double, 3> origin{0., 0., 0.};
      origin[a] = s ? high[a] : low[a];
      // e_u x e_v = e_a: outward at the high side, reversed at the low side
      add_planar_face(b, loops, Point_3(origin[0], origin[1], origin[2]), axis[u], axis[v], spacing, s == 0,
                      b.patch(faces[2 * a + s].patch), faces[2 * a + s].patch);
    }
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_FACES_H
