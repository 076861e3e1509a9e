// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Smoothing of the vertices added inside (front vertices never move). A vertex
// goes towards the mean of the ideal apexes of the faces of its star (each the
// apex of the regular tetrahedron on that face), or failing that towards the
// mean of its neighbours, and the move is kept only if every tetrahedron of its
// star stays positive (exact orientation) and the worst of them improves (by
// mean ratio or least dihedral angle: see Shape_measure).
// Moving a vertex inside its fixed star keeps the mesh a valid complex.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_SMOOTHING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_SMOOTHING_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class GT>
class Smoothing
{
public:
  using Point_3 = typename GT::Point_3;

  explicit Smoothing(Fill_state<GT>& s) : s_(s) {}

  void set_measure(Shape_measure m) { measure_ = m; }

  /// Moves vertex `v` if that improves its star; returns whether it moved.
  bool smooth_vertex(Local_vertex v)
  {
    if(s_.is_input_vertex(v))
      return false;
    const auto& star = s_.tetrahedra.around(v);
    if(star.empty())
      return false;
    const Vector_3d p = Vector_3d::from_point(s_.points[v]);
    Vector_3d ideal_sum, neighbour_sum;
    std::size_t neighbours = 0;
    const double before = worst_with(v, p);
    for(Tetrahedron_id t : star) {
      const auto& tv = s_.tetrahedra[t].v;
      int k = 0;
      while(tv[std::size_t(k)] != v)
        ++k;
      // The face opposite v, oriented with v on its positive side.
      const auto& f = Tetrahedron_store::face[opposite_face(k)];
      const Vector_3d a = Vector_3d::from_point(s_.points[tv[std::size_t(f[0])]]), b = Vector_3d::from_point(s_.points[tv[std::size_t(f[2])]]),
                    c = Vector_3d::from_point(s_.points[tv[std::size_t(f[1])]]);
      const Vector_3d n = (b - a).cross(c - a);
      const double length = n.length();
      const double edge = ((b - a).length() + (c - b).length() + (a - c).length()) / 3.0;
      if(length > 0)
        ideal_sum = ideal_sum + (a + b + c) * (1.0 / 3.0) + n * (std::sqrt(2.0 / 3.0) * edge / length);
      neighbour_sum = neighbour_sum + a + b + c;
      neighbours += 3;
    }
    const Vector_3d targets[2] = {ideal_sum * (1.0 / double(star.size())), neighbour_sum * (1.0 / double(neighbours))};
    if(measure_ == Shape_measure::min_dihedral_angle)
      return move_to_best(v, p, before, targets[0], targets[1]);
    for(const Vector_3d& target : targets)
      for(double step : {1.0, 0.5, 0.25}) {
        const Vector_3d q = p + (target - p) * step;
        if(!(worst_with(v, q) > before * 1.0001 + 1e-12))
          continue;
        const Point_3 moved(q.x, q.y, q.z);
        if(!all_positive_with(v, moved))
          continue;
        s_.points[v] = moved;
        ++s_.report.number_of_smoothing_moves;
        return true;
      }
    return false;
  }

private:
  // By the least dihedral angle, the best of several moves: towards the two targets and
  // towards the ideal apex over the face opposite `v` in the worst tetrahedron of its star
  // (the one that decides), at four step lengths.
  bool move_to_best(Local_vertex v, const Vector_3d& p, double before, const Vector_3d& ideal, const Vector_3d& mean)
  {
    Vector_3d worst_apex = ideal;
    double worst = std::numeric_limits<double>::infinity();
    for(Tetrahedron_id t : s_.tetrahedra.around(v)) {
      const auto& tv = s_.tetrahedra[t].v;
      const double q = min_dihedral_angle(Vector_3d::from_point(s_.points[tv[0]]), Vector_3d::from_point(s_.points[tv[1]]),
                                          Vector_3d::from_point(s_.points[tv[2]]), Vector_3d::from_point(s_.points[tv[3]]));
      if(q < worst) {
        worst = q;
        int k = 0;
        while(tv[std::size_t(k)] != v)
          ++k;
        const auto& f = Tetrahedron_store::face[opposite_face(k)];
        const Vector_3d a = Vector_3d::from_point(s_.points[tv[std::size_t(f[0])]]),
                      b = Vector_3d::from_point(s_.points[tv[std::size_t(f[2])]]),
                      c = Vector_3d::from_point(s_.points[tv[std::size_t(f[1])]]);
        const Vector_3d n = (b - a).cross(c - a);
        const double length = n.length();
        const double edge = ((b - a).length() + (c - b).length() + (a - c).length()) / 3.0;
        if(length > 0)
          worst_apex = (a + b + c) * (1.0 / 3.0) + n * (std::sqrt(2.0 / 3.0) * edge / length);
      }
    }
    const Vector_3d targets[3] = {worst_apex, ideal, mean};
    double best = before * 1.0001 + 1e-12;
    Vector_3d chosen;
    bool found = false;
    for(const Vector_3d& target : targets)
      for(double step : {1.0, 0.5, 0.25, 0.125}) {
        const Vector_3d q = p + (target - p) * step;
        const double quality = worst_with(v, q);
        if(!(quality > best) || !all_positive_with(v, Point_3(q.x, q.y, q.z)))
          continue;
        best = quality;
        chosen = q;
        found = true;
      }
    if(!found)
      return false;
    s_.points[v] = Point_3(chosen.x, chosen.y, chosen.z);
    ++s_.report.number_of_smoothing_moves;
    return true;
  }

  // Local face of a tetrahedron that does not contain local vertex k.
  static int opposite_face(int k)
  {
    static const int face_without[4] = {2, 3, 1, 0};
    return face_without[k];
  }

  double worst_with(Local_vertex v, const Vector_3d& q) const
  {
    double worst = std::numeric_limits<double>::infinity();
    for(Tetrahedron_id t : s_.tetrahedra.around(v)) {
      const auto& tv = s_.tetrahedra[t].v;
      Vector_3d p[4];
      for(int i = 0; i < 4; ++i)
        p[i] = tv[std::size_t(i)] == v ? q : Vector_3d::from_point(s_.points[tv[std::size_t(i)]]);
      worst = (std::min)(worst, shape_quality(measure_, p[0], p[1], p[2], p[3]));
    }
    return worst;
  }

  bool all_positive_with(Local_vertex v, const Point_3& q) const
  {
    for(Tetrahedron_id t : s_.tetrahedra.around(v)) {
      const auto& tv = s_.tetrahedra[t].v;
      const Point_3* p[4];
      for(int i = 0; i < 4; ++i)
        p[i] = tv[std::size_t(i)] == v ? &q : &s_.points[tv[std::size_t(i)]];
      if(CGAL::orientation(*p[0], *p[1], *p[2], *p[3]) != CGAL::POSITIVE)
        return false;
    }
    return true;
  }

  Fill_state<GT>& s_;
  Shape_measure measure_ = Shape_measure::mean_ratio;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_SMOOTHING_H
