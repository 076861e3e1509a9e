// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Is a candidate tetrahedron on a front face allowed? Exact, and complete: a
// tetrahedron that passes meets every front face only in the vertices, edges
// or faces they share, so it lies in the empty part and the tetrahedra made so
// far stay a simplicial complex. Checking the current front suffices: the
// filled part is on the other side of it.
//
// 1. The apex is strictly on the empty side of the base face (orientation).
// 2. No face of the tetrahedron lies on the front with the opposite orientation
//    (that would put the tetrahedron on the filled side of it).
// 3. Against every front face whose box meets the tetrahedron's box: they meet
//    properly (`Simplex_contact`). This also catches front vertices inside.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_CANDIDATE_VALIDATION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_CANDIDATE_VALIDATION_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Simplex_contact.h>

#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Front faces gathered once for all candidates of a face: every live face whose box meets `box`.
struct Nearby_faces
{
  Box_3 box;
  std::vector<Face_id> faces;
  bool gathered = false; // false: nothing gathered, every validation queries the front

  bool covers(const Box_3& b) const
  {
    if(!gathered)
      return false;
    for(int i = 0; i < 3; ++i)
      if(b.min[i] < box.min[i] || box.max[i] < b.max[i])
        return false;
    return true;
  }
};

template <class GT>
class Candidate_validation
{
public:
  using Point_3 = typename GT::Point_3;
  using Contact = Simplex_contact<GT>;

  /// Whether the tetrahedron on front face `base` with apex `apex` (a front vertex, or
  /// a new point with an id no face uses, at `apex_point`) is allowed. The faces are
  /// taken from `nearby` if its box covers the tetrahedron's, else queried again.
  /// On failure `blocker` is the front face in the way, if any.
  static bool is_valid(const Fill_state<GT>& s, Face_id base, Local_vertex apex, const Point_3& apex_point,
                       const Nearby_faces& nearby, Face_id& blocker)
  {
    blocker = no_face;
    const auto& v = s.front.face(base).v;
    const Local_vertex a = v[0], b = v[1], c = v[2];
    const Point_3 &pa = s.points[a], &pb = s.points[b], &pc = s.points[c];
    if(CGAL::orientation(pa, pb, pc, apex_point) != CGAL::NEGATIVE)
      return false;
    // The tetrahedron is (a, c, b, apex); its outward faces other than the base are
    // (a,c,apex), (c,b,apex), (a,apex,b). None may be on the front reversed.
    if(s.front.find_oriented(a, apex, c) != no_face || s.front.find_oriented(c, apex, b) != no_face ||
       s.front.find_oriented(a, b, apex) != no_face)
      return false;

    typename Contact::Simplex tetrahedron;
    tetrahedron.push_back(a, &pa);
    tetrahedron.push_back(c, &pc);
    tetrahedron.push_back(b, &pb);
    tetrahedron.push_back(apex, &apex_point);
    const Box_3 box = Box_3::around({&pa, &pb, &pc, &apex_point});
    std::vector<Face_id> queried;
    if(!nearby.covers(box))
      s.front.for_each_face_overlapping(box, [&](Face_id g) { queried.push_back(g); });
    for(Face_id f : nearby.covers(box) ? nearby.faces : queried) {
      if(f == base)
        continue;
      const auto& face = s.front.face(f);
      if(!face.alive || !face.box.overlaps(box))
        continue;
      int shared = 0;
      for(Local_vertex u : face.v)
        shared += (u == a || u == b || u == c || u == apex);
      if(shared == 3)
        continue; // a face of the tetrahedron, on the front with the same orientation: it gets closed
      typename Contact::Simplex triangle;
      for(Local_vertex u : face.v)
        triangle.push_back(u, &s.points[u]);
      if(!Contact::meet_properly(tetrahedron, triangle)) {
        blocker = f;
        return false;
      }
    }
    return true;
  }
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_CANDIDATE_VALIDATION_H
