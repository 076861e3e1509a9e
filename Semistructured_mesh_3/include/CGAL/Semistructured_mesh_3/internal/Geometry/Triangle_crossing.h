// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact "crossing with legal contacts" predicates between two triangles and
// between a segment and a triangle, the elements of a mesh or of a front.
// Elements that share vertices (by index) always touch there; that contact
// is legal. They cross if their intersection is anything more than the
// simplex spanned by the shared vertices. Every decision is an exact
// filtered predicate (orientation, coplanar_orientation, do_intersect).
//
// Vertices are compared by index only: two distinct indices at the same
// place are two vertices that touch, i.e. a crossing.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_TRIANGLE_CROSSING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_TRIANGLE_CROSSING_H

#include <CGAL/enum.h>
#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>

#include <array>
#include <utility>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Do the closed triangles `(pa[0],pa[1],pa[2])` and `(pb[0],pb[1],pb[2])`,
/// whose vertices have the indices `ia` and `ib`, intersect anywhere but in
/// the simplex spanned by their shared indices?
/// - no shared vertex: any contact is a crossing;
/// - one shared vertex: a crossing iff the edge opposite the shared vertex in
///   one triangle meets the other triangle (the intersection of two convex
///   sets through the shared vertex is a convex set from that vertex; it
///   leaves one of the triangles through that triangle's opposite edge);
/// - a shared edge: a crossing iff the triangles are coplanar and lie on the
///   same side of the edge (otherwise their planes meet in the edge's line);
/// - three shared vertices: the same face, no crossing (whether a repeated
///   face is allowed is the caller's business).
///
/// \pre neither triangle is degenerate and neither repeats an index.
template <class GT, class Index>
bool do_triangles_cross(const std::array<Index, 3>& ia, const std::array<typename GT::Point_3, 3>& pa,
                        const std::array<Index, 3>& ib, const std::array<typename GT::Point_3, 3>& pb,
                        const GT& gt = GT())
{
  int shared_a[3], shared_b[3];
  int number_shared = 0;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(ia[i] == ib[j]) {
        shared_a[number_shared] = i;
        shared_b[number_shared] = j;
        ++number_shared;
      }

  if(number_shared == 3)
    return false;

  if(number_shared == 2) {
    const auto& p = pa[shared_a[0]];
    const auto& q = pa[shared_a[1]];
    const auto& r = pa[3 - shared_a[0] - shared_a[1]];
    const auto& s = pb[3 - shared_b[0] - shared_b[1]];
    if(gt.orientation_3_object()(p, q, r, s) != COPLANAR)
      return false;
    return gt.coplanar_orientation_3_object()(p, q, r, s) == POSITIVE;
  }

  const auto triangle = gt.construct_triangle_3_object();
  const auto segment = gt.construct_segment_3_object();
  const auto do_intersect = gt.do_intersect_3_object();
  const auto ta = triangle(pa[0], pa[1], pa[2]);
  const auto tb = triangle(pb[0], pb[1], pb[2]);

  if(number_shared == 1) {
    const int i = shared_a[0], j = shared_b[0];
    const auto opposite_a = segment(pa[(i + 1) % 3], pa[(i + 2) % 3]);
    const auto opposite_b = segment(pb[(j + 1) % 3], pb[(j + 2) % 3]);
    return do_intersect(ta, opposite_b) || do_intersect(tb, opposite_a);
  }

  return do_intersect(ta, tb);
}

/// Does the closed segment `(ps[0],ps[1])`, whose end points have the indices
/// `is`, meet the closed triangle `(pt[0],pt[1],pt[2])` with indices `it`
/// anywhere but in their shared vertices?
/// - no shared vertex: any contact is a crossing;
/// - one shared vertex: the rest of the segment lies off the triangle's plane
///   (no crossing) or in it, and then it enters the triangle iff its other
///   end lies in the closed angle of the triangle at the shared vertex;
/// - both end points shared: the segment is an edge of the triangle, no crossing.
///
/// \pre the triangle is not degenerate, the segment not reduced to a point,
///      and neither repeats an index.
template <class GT, class Index>
bool does_segment_cross_triangle(const std::array<Index, 2>& is, const std::array<typename GT::Point_3, 2>& ps,
                                 const std::array<Index, 3>& it, const std::array<typename GT::Point_3, 3>& pt,
                                 const GT& gt = GT())
{
  int shared_segment = -1, shared_triangle = -1, number_shared = 0;
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 3; ++j)
      if(is[i] == it[j]) {
        shared_segment = i;
        shared_triangle = j;
        ++number_shared;
      }

  if(number_shared == 2)
    return false;

  if(number_shared == 1) {
    const auto& apex = pt[shared_triangle];
    const auto& next = pt[(shared_triangle + 1) % 3];
    const auto& previous = pt[(shared_triangle + 2) % 3];
    const auto& other_end = ps[1 - shared_segment];
    if(gt.orientation_3_object()(pt[0], pt[1], pt[2], other_end) != COPLANAR)
      return false;
    // In the plane: other_end must not lie strictly beyond either edge line at the apex.
    const auto coplanar_orientation = gt.coplanar_orientation_3_object();
    return coplanar_orientation(apex, next, previous, other_end) != NEGATIVE &&
           coplanar_orientation(apex, previous, next, other_end) != NEGATIVE;
  }

  return gt.do_intersect_3_object()(gt.construct_segment_3_object()(ps[0], ps[1]),
                                    gt.construct_triangle_3_object()(pt[0], pt[1], pt[2]));
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_TRIANGLE_CROSSING_H
