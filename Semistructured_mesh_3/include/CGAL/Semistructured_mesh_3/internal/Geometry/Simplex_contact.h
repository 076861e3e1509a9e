// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact contact tests between closed simplices (points, segments, triangles,
// tetrahedra) that may share vertices. Two simplices "meet properly" when their
// intersection is exactly the face spanned by their shared vertices (empty if
// they share none): that is the condition for a set of simplices to form a
// simplicial complex, and the one the advancing front checks for every candidate
// tetrahedron against every nearby front face.
//
// Shared vertices are reduced away rather than special-cased. With s a shared
// vertex, A' and B' the faces of A and B opposite s and S the shared set,
//     A n B = conv(S)   iff   A n B' = conv(S - s)  and  A' n B = conv(S - s),
// because A and B are cones from s cut by A' and B': a ray from s through a
// point of A n B leaves one of them first, on A' or on B'. After at most three
// reductions the question is whether two vertex-disjoint closed simplices
// intersect at all, which CGAL answers with exact filtered predicates.
//
// Used by the advancing front (candidate against front), the prism checks
// (crossing search) and check_mesh() (boundary self-intersection, boundary
// faces against cells): one definition of a legal contact for the whole
// package.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_SIMPLEX_CONTACT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_SIMPLEX_CONTACT_H

#include <CGAL/Intersections_3/Segment_3_Segment_3.h>
#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class K>
class Simplex_contact
{
public:
  using Point_3 = typename K::Point_3;
  using Segment_3 = typename K::Segment_3;
  using Triangle_3 = typename K::Triangle_3;

  /// A simplex of 1 to 4 vertices, each known by an id (equal ids = the same vertex).
  struct Simplex
  {
    int size = 0;
    std::array<std::uint32_t, 4> id{};
    std::array<const Point_3*, 4> point{};

    void push_back(std::uint32_t i, const Point_3* p)
    {
      id[std::size_t(size)] = i;
      point[std::size_t(size)] = p;
      ++size;
    }

    Simplex without(int k) const
    {
      Simplex s;
      for(int i = 0; i < size; ++i)
        if(i != k)
          s.push_back(id[std::size_t(i)], point[std::size_t(i)]);
      return s;
    }

    const Point_3& operator[](int i) const { return *point[std::size_t(i)]; }
  };

  /// The simplex of the points `points` (which must outlive it), vertex `i` known by `ids[i]`.
  template <class Index, std::size_t N>
  static Simplex simplex(const std::array<Index, N>& ids, const std::array<Point_3, N>& points)
  {
    static_assert(N >= 1 && N <= 4, "a simplex has 1 to 4 vertices");
    Simplex s;
    for(std::size_t i = 0; i < N; ++i)
      s.push_back(std::uint32_t(ids[i]), &points[i]);
    return s;
  }

  /// True iff `a` and `b` intersect exactly in the face spanned by their shared vertices.
  /// Both must be non-degenerate (a triangle not flat, a tetrahedron of non-zero volume).
  static bool meet_properly(const Simplex& a, const Simplex& b)
  {
    if(separated_through_shared_vertices(a, b))
      return true;
    for(int i = 0; i < a.size; ++i)
      for(int j = 0; j < b.size; ++j)
        if(a.id[std::size_t(i)] == b.id[std::size_t(j)]) {
          const Simplex a_opposite = a.without(i), b_opposite = b.without(j);
          return (b_opposite.size == 0 || meet_properly(a, b_opposite)) &&
                 (a_opposite.size == 0 || meet_properly(a_opposite, b));
        }
    return !intersect(a, b);
  }

  /// True iff the closed simplices `a` and `b` (no shared vertex) have a common point.
  static bool intersect(const Simplex& a, const Simplex& b)
  {
    if(a.size < b.size)
      return intersect(b, a);
    if(boxes_are_disjoint(a, b))
      return false;
    switch(a.size * 4 + b.size) {
    case 4 + 1: return a[0] == b[0];
    case 8 + 1: return on_segment(b[0], a[0], a[1]);
    case 8 + 2: return CGAL::do_intersect(Segment_3(a[0], a[1]), Segment_3(b[0], b[1]));
    case 12 + 1: return in_triangle(b[0], a[0], a[1], a[2]);
    case 12 + 2: return CGAL::do_intersect(Segment_3(b[0], b[1]), Triangle_3(a[0], a[1], a[2]));
    case 12 + 3:
      if(all_on_one_side_of_plane(a, b) || all_on_one_side_of_plane(b, a))
        return false;
      return CGAL::do_intersect(Triangle_3(a[0], a[1], a[2]), Triangle_3(b[0], b[1], b[2]));
    case 16 + 1: return in_tetrahedron(b[0], a);
    case 16 + 2:
    case 16 + 3: return tetrahedron_intersects(a, b);
    default: return tetrahedron_intersects(a, b) || tetrahedron_intersects(b, a);
    }
  }

private:
  static bool shares(const Simplex& s, std::uint32_t id)
  {
    for(int i = 0; i < s.size; ++i)
      if(s.id[std::size_t(i)] == id)
        return true;
    return false;
  }

  // A shortcut, exact and common: a plane through the shared vertices with everything
  // else of one simplex strictly on one side, and (for a tetrahedron's face) the other
  // simplex on the far side of it, leaves nothing in common but the shared face.
  static bool separated_through_shared_vertices(const Simplex& a, const Simplex& b)
  {
    if(a.size == 4 && b.size == 3)
      return plane_of_tetrahedron_separates(a, b) || plane_of_triangle_separates(b, a);
    if(a.size == 3 && b.size == 3)
      return plane_of_triangle_separates(a, b) || plane_of_triangle_separates(b, a);
    return false;
  }

  // The plane of triangle `t` with every vertex of `s` not shared with `t` strictly on one
  // side: `s` meets that plane in its vertices shared with `t` only.
  static bool plane_of_triangle_separates(const Simplex& t, const Simplex& s)
  {
    CGAL::Orientation side = CGAL::COPLANAR;
    int shared = 0;
    for(int i = 0; i < s.size; ++i) {
      if(shares(t, s.id[std::size_t(i)])) {
        ++shared;
        continue;
      }
      const CGAL::Orientation o = CGAL::orientation(t[0], t[1], t[2], s[i]);
      if(o == CGAL::COPLANAR || (side != CGAL::COPLANAR && o != side))
        return false;
      side = o;
    }
    return shared > 0 && side != CGAL::COPLANAR;
  }

  // A face of tetrahedron `t` through all the shared vertices with every other vertex of
  // `s` strictly outside it.
  static bool plane_of_tetrahedron_separates(const Simplex& t, const Simplex& s)
  {
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    const CGAL::Orientation volume = CGAL::orientation(t[0], t[1], t[2], t[3]);
    for(int k = 0; k < 4; ++k) {
      // The face opposite vertex k must hold every shared vertex: k itself is not shared.
      if(shares(s, t.id[std::size_t(k)]))
        continue;
      bool outside = true;
      int shared = 0;
      for(int i = 0; i < s.size && outside; ++i) {
        if(shares(t, s.id[std::size_t(i)])) {
          ++shared;
          continue;
        }
        outside = CGAL::orientation(t[face[k][0]], t[face[k][1]], t[face[k][2]], s[i]) == volume;
      }
      if(outside && shared > 0)
        return true;
    }
    return false;
  }

  static bool boxes_are_disjoint(const Simplex& a, const Simplex& b)
  {
    for(int c = 0; c < 3; ++c) {
      double a_min = CGAL::to_double(a[0][c]), a_max = a_min, b_min = CGAL::to_double(b[0][c]), b_max = b_min;
      for(int i = 1; i < a.size; ++i) {
        a_min = (std::min)(a_min, CGAL::to_double(a[i][c]));
        a_max = (std::max)(a_max, CGAL::to_double(a[i][c]));
      }
      for(int i = 1; i < b.size; ++i) {
        b_min = (std::min)(b_min, CGAL::to_double(b[i][c]));
        b_max = (std::max)(b_max, CGAL::to_double(b[i][c]));
      }
      if(a_max < b_min || b_max < a_min)
        return true;
    }
    return false;
  }

  static bool on_segment(const Point_3& p, const Point_3& s, const Point_3& t)
  {
    return CGAL::collinear(s, t, p) && CGAL::collinear_are_ordered_along_line(s, p, t);
  }

  static bool in_triangle(const Point_3& p, const Point_3& a, const Point_3& b, const Point_3& c)
  {
    return CGAL::coplanar(a, b, c, p) && CGAL::coplanar_orientation(a, b, c, p) != CGAL::NEGATIVE &&
           CGAL::coplanar_orientation(b, c, a, p) != CGAL::NEGATIVE &&
           CGAL::coplanar_orientation(c, a, b, p) != CGAL::NEGATIVE;
  }

  // Closed tetrahedron: no barycentric coordinate of `p` has the sign opposite to the volume.
  static bool in_tetrahedron(const Point_3& p, const Simplex& t)
  {
    const CGAL::Orientation volume = CGAL::orientation(t[0], t[1], t[2], t[3]);
    const CGAL::Orientation opposite = CGAL::Orientation(-int(volume));
    return CGAL::orientation(p, t[1], t[2], t[3]) != opposite && CGAL::orientation(t[0], p, t[2], t[3]) != opposite &&
           CGAL::orientation(t[0], t[1], p, t[3]) != opposite && CGAL::orientation(t[0], t[1], t[2], p) != opposite;
  }

  // A plane of a face of `a` (a triangle, or a tetrahedron's face) with every vertex of `b` strictly on one side.
  static bool all_on_one_side_of_plane(const Simplex& a, const Simplex& b)
  {
    auto separated_by = [&](const Point_3& p, const Point_3& q, const Point_3& r) {
      const CGAL::Orientation first = CGAL::orientation(p, q, r, b[0]);
      if(first == CGAL::COPLANAR)
        return false;
      for(int i = 1; i < b.size; ++i)
        if(CGAL::orientation(p, q, r, b[i]) != first)
          return false;
      return true;
    };
    if(a.size == 3)
      return separated_by(a[0], a[1], a[2]);
    // For a tetrahedron only the outer side of a face separates. These faces are oriented
    // outward for a positive tetrahedron, so the outer side has the sign of the volume.
    const CGAL::Orientation volume = CGAL::orientation(a[0], a[1], a[2], a[3]);
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    for(const auto& f : face) {
      bool all_outside = true;
      for(int i = 0; i < b.size && all_outside; ++i)
        all_outside = CGAL::orientation(a[f[0]], a[f[1]], a[f[2]], b[i]) == volume;
      if(all_outside)
        return true;
    }
    return false;
  }

  // `t` a tetrahedron, `s` a segment or a triangle (or a tetrahedron: one direction of the test).
  // A vertex of the closed intersection of two convex polytopes is a vertex of one inside
  // the other, or an edge of one meeting a face of the other; so these tests suffice.
  static bool tetrahedron_intersects(const Simplex& t, const Simplex& s)
  {
    if(all_on_one_side_of_plane(t, s))
      return false;
    if(s.size == 3 && all_on_one_side_of_plane(s, t))
      return false;
    for(int i = 0; i < s.size; ++i)
      if(in_tetrahedron(s[i], t))
        return true;
    static const int tetrahedron_face[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    const int s_edges = s.size == 2 ? 1 : (s.size == 3 ? 3 : 6);
    for(int e = 0; e < s_edges; ++e) {
      const Segment_3 segment = s.size == 3 ? Segment_3(s[e], s[(e + 1) % 3]) : Segment_3(s[edge[e][0]], s[edge[e][1]]);
      for(const auto& f : tetrahedron_face)
        if(CGAL::do_intersect(segment, Triangle_3(t[f[0]], t[f[1]], t[f[2]])))
          return true;
    }
    if(s.size == 3) {
      const Triangle_3 triangle(s[0], s[1], s[2]);
      for(const auto& e : edge)
        if(CGAL::do_intersect(Segment_3(t[e[0]], t[e[1]]), triangle))
          return true;
    }
    return false;
  }
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_SIMPLEX_CONTACT_H
