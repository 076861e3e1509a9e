// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Vertex insertion for the tetrahedra that flips and smoothing leave with a
// small dihedral angle, typically one with its four vertices on the front (no
// vertex to move, every flip worse): the tetrahedron and its neighbours across
// its faces (one ring, or two) form a cavity, and a new vertex joined to every
// boundary face of the cavity replaces them, if every new tetrahedron is
// positive (exact orientation) and the worst dihedral angle of the cavity
// rises. The cavity's boundary faces stay, so the front never changes (an
// interior vertex the cavity encloses goes).
//
// Why exact positivity is enough: the new tetrahedra have the cavity's
// boundary; if they are all positive they cover the cavity exactly once (the
// count of tetrahedra over a point is the winding number of that boundary
// around it), so the mesh stays a valid complex.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_VERTEX_INSERTION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_VERTEX_INSERTION_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Smoothing.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class GT>
class Vertex_insertion
{
public:
  using Point_3 = typename GT::Point_3;
  using Tet = std::array<Local_vertex, 4>;

  explicit Vertex_insertion(Fill_state<GT>& s) : s_(s), smoothing_(s)
  {
    smoothing_.set_measure(Shape_measure::min_dihedral_angle);
  }

  /// Replaces tetrahedron `t` and its neighbours (one ring across faces, else
  /// two) by the star of a new vertex, if that raises their least dihedral
  /// angle; returns whether it did.
  bool try_insert(Tetrahedron_id t)
  {
    return try_insert(t, 1) || try_insert(t, 2);
  }

private:
  bool try_insert(Tetrahedron_id t, int rings)
  {
    std::vector<Tetrahedron_id> cavity{t};
    std::size_t grown = 0;
    for(int ring = 0; ring < rings; ++ring) {
      const std::size_t end = cavity.size();
      for(; grown < end; ++grown) {
        const Tet w = s_.tetrahedra[cavity[grown]].v;
        for(const auto& f : Tetrahedron_store::face) {
          const Local_vertex a = w[std::size_t(f[0])], b = w[std::size_t(f[1])], c = w[std::size_t(f[2])];
          for(Tetrahedron_id u : s_.tetrahedra.around(a))
            if(u != cavity[grown] && s_.tetrahedra.has_vertex(u, b) && s_.tetrahedra.has_vertex(u, c)) {
              if(std::find(cavity.begin(), cavity.end(), u) == cavity.end())
                cavity.push_back(u);
              break;
            }
        }
      }
    }
    const Tet v = s_.tetrahedra[t].v;
    double before = std::numeric_limits<double>::infinity();
    for(Tetrahedron_id u : cavity)
      before = (std::min)(before, quality(s_.tetrahedra[u].v));

    // The boundary faces, each as the base of a new tetrahedron (apex last, positive when
    // the apex is inside): a face of a cavity tetrahedron that no other one has.
    std::vector<std::array<Local_vertex, 3>> bases;
    std::vector<Local_vertex> corners;
    for(Tetrahedron_id u : cavity) {
      const Tet& w = s_.tetrahedra[u].v;
      for(const auto& f : Tetrahedron_store::face) {
        const Local_vertex a = w[std::size_t(f[0])], b = w[std::size_t(f[1])], c = w[std::size_t(f[2])];
        bool inner = false;
        for(Tetrahedron_id o : cavity)
          inner = inner || (o != u && s_.tetrahedra.has_vertex(o, a) && s_.tetrahedra.has_vertex(o, b) &&
                            s_.tetrahedra.has_vertex(o, c));
        if(!inner)
          bases.push_back({{a, c, b}});
      }
      corners.insert(corners.end(), w.begin(), w.end());
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());

    // Candidate positions: the mean of the ideal apexes of the boundary faces (the apex of
    // the regular tetrahedron on each, inside), the centroid of the cavity's vertices, the
    // centroid of `t`.
    Vector_3d ideal, centroid, middle;
    for(const auto& base : bases) {
      const Vector_3d a = Vector_3d::from_point(s_.points[base[0]]), b = Vector_3d::from_point(s_.points[base[1]]),
                    c = Vector_3d::from_point(s_.points[base[2]]);
      const Vector_3d n = (b - a).cross(c - a);
      const double length = n.length();
      const double edge = ((b - a).length() + (c - b).length() + (a - c).length()) / 3.0;
      ideal = ideal + (a + b + c) * (1.0 / 3.0);
      if(length > 0)
        ideal = ideal + n * (std::sqrt(2.0 / 3.0) * edge / length);
    }
    ideal = ideal * (1.0 / double(bases.size()));
    for(Local_vertex u : corners)
      centroid = centroid + Vector_3d::from_point(s_.points[u]);
    centroid = centroid * (1.0 / double(corners.size()));
    for(Local_vertex u : v)
      middle = middle + Vector_3d::from_point(s_.points[u]) * 0.25;

    Vector_3d candidates[4] = {ideal, centroid, middle, middle};
    // The fourth: a pattern search from the best of the three, by the least dihedral angle of the star (a
    // cavity across a thin slab, its faces on both sides, rarely has its best point at a centroid).
    {
      int start = 0;
      double value = -std::numeric_limits<double>::infinity();
      for(int i = 0; i < 3; ++i) {
        const double q = signed_worst_with(bases, candidates[i]);
        if(q > value) {
          value = q;
          start = i;
        }
      }
      Vector_3d at = candidates[start];
      double step = 0;
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j)
          step += (Vector_3d::from_point(s_.points[v[std::size_t(i)]]) - Vector_3d::from_point(s_.points[v[std::size_t(j)]])).length();
      step *= 0.25 / 6.0;
      for(int round = 0; round < 40 && step > 0; ++round) {
        bool moved = false;
        for(int axis = 0; axis < 3 && !moved; ++axis)
          for(double sign : {1.0, -1.0}) {
            const Vector_3d q = at + Vector_3d{axis == 0 ? sign * step : 0.0, axis == 1 ? sign * step : 0.0,
                                           axis == 2 ? sign * step : 0.0};
            const double w = signed_worst_with(bases, q);
            if(w > value) {
              value = w;
              at = q;
              moved = true;
              break;
            }
          }
        if(!moved)
          step *= 0.5;
      }
      candidates[3] = at;
    }
    double best = before;
    int chosen = -1;
    for(int i = 0; i < 4; ++i) {
      const double q = worst_with(bases, candidates[i]);
      if(q > best && valid_with(bases, candidates[i])) {
        best = q;
        chosen = i;
      }
    }
    if(chosen < 0)
      return false;

    for(Tetrahedron_id u : cavity)
      s_.tetrahedra.remove(u);
    const Vector_3d& p = candidates[chosen];
    const Local_vertex apex = s_.add_vertex(Point_3(p.x, p.y, p.z));
    for(const auto& base : bases)
      s_.tetrahedra.add({{base[0], base[1], base[2], apex}});
    ++s_.report.number_of_vertex_insertions;
    // The new vertex is free: move it to where its star is best.
    for(int move = 0; move < 8 && smoothing_.smooth_vertex(apex); ++move) {
    }
    return true;
  }

  double quality(const Tet& t) const
  {
    return min_dihedral_angle(Vector_3d::from_point(s_.points[t[0]]), Vector_3d::from_point(s_.points[t[1]]), Vector_3d::from_point(s_.points[t[2]]),
                              Vector_3d::from_point(s_.points[t[3]]));
  }

  double worst_with(const std::vector<std::array<Local_vertex, 3>>& bases, const Vector_3d& p) const
  {
    double worst = std::numeric_limits<double>::infinity();
    for(const auto& base : bases)
      worst = (std::min)(worst, min_dihedral_angle(Vector_3d::from_point(s_.points[base[0]]), Vector_3d::from_point(s_.points[base[1]]),
                                                   Vector_3d::from_point(s_.points[base[2]]), p));
    return worst;
  }

  // The least dihedral angle of the star of `p` over `bases` if all its tetrahedra are positive, else (below
  // any angle) the least signed distance of `p` from the planes of the bases, over their size: a search can
  // climb out of the points that do not see every base (in floating point: the exact test is valid_with()).
  double signed_worst_with(const std::vector<std::array<Local_vertex, 3>>& bases, const Vector_3d& p) const
  {
    double least = std::numeric_limits<double>::infinity();
    for(const auto& base : bases) {
      const Vector_3d a = Vector_3d::from_point(s_.points[base[0]]), b = Vector_3d::from_point(s_.points[base[1]]),
                    c = Vector_3d::from_point(s_.points[base[2]]);
      const Vector_3d n = (b - a).cross(c - a);
      const double area2 = n.length();
      if(!(area2 > 0))
        return -std::numeric_limits<double>::infinity();
      const double size = ((b - a).length() + (c - b).length() + (a - c).length()) / 3.0;
      least = (std::min)(least, n.dot(p - a) / area2 / size);
    }
    return least > 0 ? worst_with(bases, p) : least;
  }

  // Every new tetrahedron positive by the exact predicate, none flat to the precision of its coordinates.
  bool valid_with(const std::vector<std::array<Local_vertex, 3>>& bases, const Vector_3d& p) const
  {
    const Point_3 q(p.x, p.y, p.z);
    const Vector_3d rounded = Vector_3d::from_point(q);
    for(const auto& base : bases) {
      if(CGAL::orientation(s_.points[base[0]], s_.points[base[1]], s_.points[base[2]], q) != CGAL::POSITIVE)
        return false;
      if(!(mean_ratio(Vector_3d::from_point(s_.points[base[0]]), Vector_3d::from_point(s_.points[base[1]]),
                      Vector_3d::from_point(s_.points[base[2]]), rounded) >= numerically_flat_quality))
        return false;
    }
    return true;
  }

  Fill_state<GT>& s_;
  Smoothing<GT> smoothing_;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_VERTEX_INSERTION_H
