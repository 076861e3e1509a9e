// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Topological flips that raise the worst quality (mean ratio, or least
// dihedral angle: see Shape_measure) of the tetrahedra they touch: 2-3 (a face
// shared by two tetrahedra becomes an edge shared by three), 3-2, 4-4 and
// general edge removal (an edge shared by three to seven tetrahedra is
// removed). Only interior faces and edges are flipped (a face with two
// tetrahedra, an edge with a closed ring of them), so the boundary never
// changes.
//
// Why exact positivity is enough: the new tetrahedra have the same boundary
// as the old ones; if they are all positive (exact orientation) they cover the
// same region exactly once, so the mesh stays a valid complex.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FLIPS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FLIPS_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class GT>
class Flips
{
public:
  using Tet = std::array<Local_vertex, 4>;

  explicit Flips(Fill_state<GT>& s) : s_(s) {}

  void set_measure(Shape_measure m) { measure_ = m; }

  double quality(const Tet& t) const
  {
    return shape_quality(measure_, Vector_3d::from_point(s_.points[t[0]]), Vector_3d::from_point(s_.points[t[1]]),
                         Vector_3d::from_point(s_.points[t[2]]), Vector_3d::from_point(s_.points[t[3]]));
  }

  /// 2-3 flip of local face `k` of tetrahedron `t`, if it raises the worst quality.
  bool try_face_flip(Tetrahedron_id t, int k)
  {
    const Tet& v = s_.tetrahedra[t].v;
    const auto& f = Tetrahedron_store::face[k];
    // (x,y,z) with the apex d of t on its positive side; e is across the face.
    const Local_vertex x = v[std::size_t(f[0])], y = v[std::size_t(f[2])], z = v[std::size_t(f[1])];
    const Local_vertex d = v[std::size_t(6 - f[0] - f[1] - f[2])];
    Tetrahedron_id other = Tetrahedron_id(-1);
    for(Tetrahedron_id u : s_.tetrahedra.around(x))
      if(u != t && s_.tetrahedra.has_vertex(u, y) && s_.tetrahedra.has_vertex(u, z)) {
        other = u;
        break;
      }
    if(other == Tetrahedron_id(-1))
      return false; // a boundary face
    Local_vertex e = 0;
    for(Local_vertex w : s_.tetrahedra[other].v)
      if(w != x && w != y && w != z)
        e = w;
    const std::array<Tet, 3> created{{{{x, y, e, d}}, {{y, z, e, d}}, {{z, x, e, d}}}};
    const double before = (std::min)(quality(v), quality(s_.tetrahedra[other].v));
    if(!improves(created.begin(), created.end(), before))
      return false;
    s_.tetrahedra.remove(t);
    s_.tetrahedra.remove(other);
    for(const Tet& c : created)
      s_.tetrahedra.add(c);
    ++s_.report.number_of_flips_2_3;
    return true;
  }

  /// The largest ring of tetrahedra around an edge that edge removal handles.
  static constexpr std::size_t max_ring = 7;

  /// Removes edge (a,b) shared by 3 to `max_ring` tetrahedra (3-2, 4-4 and
  /// general edge removal), if that raises the worst quality. The ring of
  /// vertices around the edge is re-triangulated by the triangulation that
  /// maximises its worst tetrahedron (dynamic programming over the ring's
  /// polygon, O(n^3)); each triangle gives the tetrahedra on a and on b.
  bool try_edge_removal(Local_vertex a, Local_vertex b)
  {
    std::vector<Tetrahedron_id> ring_tets;
    for(Tetrahedron_id u : s_.tetrahedra.around(a))
      if(s_.tetrahedra.has_vertex(u, b))
        ring_tets.push_back(u);
    const std::size_t n = ring_tets.size();
    if(n < 3 || n > max_ring)
      return false;
    // Each tetrahedron is (a, b, x, y) up to an even permutation: x -> y around the edge.
    std::array<Local_vertex, max_ring> from{}, to{};
    double before = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < n; ++i) {
      const Tet& t = s_.tetrahedra[ring_tets[i]].v;
      before = (std::min)(before, quality(t));
      std::array<Local_vertex, 2> rest{};
      int r = 0;
      for(Local_vertex w : t)
        if(w != a && w != b)
          rest[std::size_t(r++)] = w;
      if(!even_permutation(t, {{a, b, rest[0], rest[1]}}))
        std::swap(rest[0], rest[1]);
      from[i] = rest[0];
      to[i] = rest[1];
    }
    // The ring must close: the edge is interior.
    std::array<Local_vertex, max_ring> ring{};
    ring[0] = from[0];
    for(std::size_t i = 1; i <= n; ++i) {
      std::size_t j = 0;
      while(j < n && from[j] != ring[i - 1])
        ++j;
      if(j == n)
        return false;
      if(i == n) {
        if(to[j] != ring[0])
          return false;
      } else
        ring[i] = to[j];
    }
    // best[i][j]: the worst tetrahedron of the best triangulation of the sub-polygon ring[i..j].
    const double none = std::numeric_limits<double>::infinity();
    double best[max_ring][max_ring];
    std::size_t apex[max_ring][max_ring] = {};
    for(std::size_t i = 0; i + 1 < n; ++i)
      best[i][i + 1] = none;
    for(std::size_t length = 2; length < n; ++length)
      for(std::size_t i = 0; i + length < n; ++i) {
        const std::size_t j = i + length;
        best[i][j] = -none;
        for(std::size_t k = i + 1; k < j; ++k) {
          const double q = (std::min)({best[i][k], best[k][j], quality({{ring[i], ring[k], ring[j], b}}),
                                       quality({{ring[i], ring[j], ring[k], a}})});
          if(q > best[i][j]) {
            best[i][j] = q;
            apex[i][j] = k;
          }
        }
      }
    if(!(best[0][n - 1] > before))
      return false;
    std::vector<Tet> created;
    std::vector<std::array<std::size_t, 2>> pending{{{0, n - 1}}};
    while(!pending.empty()) {
      const std::size_t i = pending.back()[0], j = pending.back()[1];
      pending.pop_back();
      if(j < i + 2)
        continue;
      const std::size_t k = apex[i][j];
      created.push_back({{ring[i], ring[k], ring[j], b}});
      created.push_back({{ring[i], ring[j], ring[k], a}});
      pending.push_back({{i, k}});
      pending.push_back({{k, j}});
    }
    if(!improves(created.begin(), created.end(), before))
      return false;
    for(Tetrahedron_id u : ring_tets)
      s_.tetrahedra.remove(u);
    for(const Tet& c : created)
      s_.tetrahedra.add(c);
    if(n == 3)
      ++s_.report.number_of_flips_3_2;
    else if(n == 4)
      ++s_.report.number_of_flips_4_4;
    else
      ++s_.report.number_of_edge_removals;
    return true;
  }

private:
  static bool even_permutation(const Tet& reference, const Tet& p)
  {
    std::array<int, 4> position{};
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j)
        if(p[std::size_t(i)] == reference[std::size_t(j)])
          position[std::size_t(i)] = j;
    int inversions = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        inversions += position[std::size_t(i)] > position[std::size_t(j)];
    return inversions % 2 == 0;
  }

  template <class It>
  double worst(It begin, It end) const
  {
    double q = std::numeric_limits<double>::infinity();
    for(It it = begin; it != end; ++it)
      q = (std::min)(q, quality(*it));
    return q;
  }

  // All positive (exact), none flat to the precision of its coordinates, and a worst quality above `before`.
  template <class It>
  bool improves(It begin, It end, double before) const
  {
    if(!(worst(begin, end) > before))
      return false;
    for(It it = begin; it != end; ++it) {
      const Tet& t = *it;
      if(measure_ != Shape_measure::mean_ratio &&
         !(mean_ratio(Vector_3d::from_point(s_.points[t[0]]), Vector_3d::from_point(s_.points[t[1]]), Vector_3d::from_point(s_.points[t[2]]),
                      Vector_3d::from_point(s_.points[t[3]])) >= numerically_flat_quality))
        return false;
      if(CGAL::orientation(s_.points[t[0]], s_.points[t[1]], s_.points[t[2]], s_.points[t[3]]) != CGAL::POSITIVE)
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

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FLIPS_H
