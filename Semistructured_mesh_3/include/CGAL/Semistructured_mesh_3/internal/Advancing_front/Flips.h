// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Topological flips that raise the worst mean ratio of the tetrahedra they
// touch: 2-3 (a face shared by two tetrahedra becomes an edge shared by three),
// 3-2 and 4-4 (an edge shared by three or four is removed). Only interior faces
// and edges are flipped (a face with two tetrahedra, an edge with a closed ring
// of them), so the boundary never changes.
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

  double quality(const Tet& t) const
  {
    return mean_ratio(Vector3::of(s_.points[t[0]]), Vector3::of(s_.points[t[1]]), Vector3::of(s_.points[t[2]]),
                      Vector3::of(s_.points[t[3]]));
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

  /// Removes edge (a,b) by a 3-2 or 4-4 flip, if that raises the worst quality.
  bool try_edge_removal(Local_vertex a, Local_vertex b)
  {
    std::vector<Tetrahedron_id> ring_tets;
    for(Tetrahedron_id u : s_.tetrahedra.around(a))
      if(s_.tetrahedra.has_vertex(u, b))
        ring_tets.push_back(u);
    const std::size_t n = ring_tets.size();
    if(n != 3 && n != 4)
      return false;
    // Each tetrahedron is (a, b, x, y) up to an even permutation: x -> y around the edge.
    std::array<Local_vertex, 4> from{}, to{};
    double before = 2;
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
    std::array<Local_vertex, 4> ring{};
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
    std::vector<Tet> best;
    double best_quality = before;
    auto consider = [&](std::vector<Tet> created) {
      if(improves(created.begin(), created.end(), best_quality)) {
        best_quality = worst(created.begin(), created.end());
        best = std::move(created);
      }
    };
    if(n == 3)
      consider({{{ring[0], ring[1], ring[2], b}}, {{ring[0], ring[2], ring[1], a}}});
    else
      for(std::size_t o = 0; o < 2; ++o) {
        const Local_vertex r0 = ring[o], r1 = ring[o + 1], r2 = ring[o + 2], r3 = ring[(o + 3) % 4];
        consider({{{r0, r1, r2, b}}, {{r0, r2, r1, a}}, {{r0, r2, r3, b}}, {{r0, r3, r2, a}}});
      }
    if(best.empty())
      return false;
    for(Tetrahedron_id u : ring_tets)
      s_.tetrahedra.remove(u);
    for(const Tet& c : best)
      s_.tetrahedra.add(c);
    if(n == 3)
      ++s_.report.number_of_flips_3_2;
    else
      ++s_.report.number_of_flips_4_4;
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
    double q = 2;
    for(It it = begin; it != end; ++it)
      q = (std::min)(q, quality(*it));
    return q;
  }

  // All positive (exact) and a worst quality above `before`.
  template <class It>
  bool improves(It begin, It end, double before) const
  {
    if(!(worst(begin, end) > before))
      return false;
    for(It it = begin; it != end; ++it) {
      const Tet& t = *it;
      if(CGAL::orientation(s_.points[t[0]], s_.points[t[1]], s_.points[t[2]], s_.points[t[3]]) != CGAL::POSITIVE)
        return false;
    }
    return true;
  }

  Fill_state<GT>& s_;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FLIPS_H
