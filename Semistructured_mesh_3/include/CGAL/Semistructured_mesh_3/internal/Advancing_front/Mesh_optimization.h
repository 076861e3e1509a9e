// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality improvement after the fill: each pass flips around the poor
// tetrahedra (slivers first: the mean ratio is near zero for them), then
// smooths every interior vertex, then flips again. A last pass works on the
// tetrahedra with a small dihedral angle, by that angle: the mean ratio ranks
// some of them (wedges, caps next to a fixed front) fair, and its flips and
// moves may leave them as they are; where neither flips nor moves help (four
// vertices on the front), a new vertex replaces the tetrahedron and its
// neighbours. Front vertices and faces never change.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_MESH_OPTIMIZATION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_MESH_OPTIMIZATION_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Flips.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Smoothing.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Vertex_insertion.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class GT>
class Mesh_optimization
{
public:
  /// Tetrahedra with a mean ratio below this get flips tried around them.
  static constexpr double poor_quality = 0.5;
  /// The interior vertices of tetrahedra with a mean ratio below this get smoothed.
  static constexpr double fair_quality = 0.7;
  /// Tetrahedra with a dihedral angle below this (degrees) get the last pass.
  static constexpr double small_dihedral_angle = 20.0;

  explicit Mesh_optimization(Fill_state<GT>& s) : s_(s), flips_(s), smoothing_(s), insertion_(s) {}

  void run(int passes)
  {
    for(int pass = 0; pass < passes; ++pass) {
      const std::size_t flipped = flip_poor_tetrahedra();
      // Smoothing where it can matter: the interior vertices of tetrahedra below `fair_quality`.
      std::vector<char> listed(s_.points.size(), 0);
      std::vector<Local_vertex> to_smooth;
      const std::vector<double> quality = qualities();
      for(Tetrahedron_id t = 0; t < s_.tetrahedra.number_of_slots(); ++t)
        if(quality[t] < fair_quality)
          for(Local_vertex u : s_.tetrahedra[t].v)
            if(!s_.is_input_vertex(u) && !listed[u]) {
              listed[u] = 1;
              to_smooth.push_back(u);
            }
      std::sort(to_smooth.begin(), to_smooth.end());
      std::size_t moved = 0;
      for(Local_vertex v : to_smooth)
        moved += smoothing_.smooth_vertex(v);
      const std::size_t flipped_again = flip_poor_tetrahedra();
      s_.tetrahedra.compact();
      if(flipped + moved + flipped_again == 0)
        break;
    }
    if(passes > 0)
      raise_small_dihedral_angles(passes);
  }

private:
  // Flips around each tetrahedron with a dihedral angle under `small_dihedral_angle`, worst
  // first, then moves its interior vertices, then inserts a vertex where it is still small;
  // every change raises the least dihedral angle of the tetrahedra it touches.
  void raise_small_dihedral_angles(int passes)
  {
    flips_.set_measure(Shape_measure::min_dihedral_angle);
    smoothing_.set_measure(Shape_measure::min_dihedral_angle);
    for(int pass = 0; pass < passes; ++pass) {
      std::size_t changes = flip_around(tetrahedra_below(small_dihedral_angle));
      std::vector<Local_vertex> to_smooth;
      for(const auto& entry : tetrahedra_below(small_dihedral_angle))
        for(Local_vertex u : s_.tetrahedra[entry.second].v)
          if(!s_.is_input_vertex(u))
            to_smooth.push_back(u);
      std::sort(to_smooth.begin(), to_smooth.end());
      to_smooth.erase(std::unique(to_smooth.begin(), to_smooth.end()), to_smooth.end());
      for(Local_vertex v : to_smooth)
        for(int move = 0; move < 4 && smoothing_.smooth_vertex(v); ++move)
          ++changes;
      for(const auto& entry : tetrahedra_below(small_dihedral_angle))
        if(s_.tetrahedra[entry.second].alive)
          changes += insertion_.try_insert(entry.second);
      s_.tetrahedra.compact();
      if(changes == 0)
        break;
    }
    flips_.set_measure(Shape_measure::mean_ratio);
    smoothing_.set_measure(Shape_measure::mean_ratio);
  }

  // The quality of each tetrahedron by the flips' measure (infinity for a free slot), measured
  // on all cores: each is a function of its tetrahedron alone, so the figures do not depend
  // on the number of threads. The passes scan every tetrahedron several times.
  std::vector<double> qualities() const
  {
    std::vector<double> quality(s_.tetrahedra.number_of_slots(), std::numeric_limits<double>::infinity());
    for_each_index(
      0, quality.size(),
      [&](std::size_t t) {
        if(s_.tetrahedra[Tetrahedron_id(t)].alive)
          quality[t] = flips_.quality(s_.tetrahedra[Tetrahedron_id(t)].v);
      },
      true, 4096);
    return quality;
  }

  // The live tetrahedra whose quality, by the flips' measure, is below `bound`, worst first.
  std::vector<std::pair<double, Tetrahedron_id>> tetrahedra_below(double bound) const
  {
    const std::vector<double> quality = qualities();
    std::vector<std::pair<double, Tetrahedron_id>> found;
    for(Tetrahedron_id t = 0; t < quality.size(); ++t)
      if(quality[t] < bound)
        found.push_back({quality[t], t});
    std::sort(found.begin(), found.end());
    return found;
  }

  // Edge removals, then 2-3 flips, on each listed tetrahedron still alive; returns the number of flips.
  std::size_t flip_around(const std::vector<std::pair<double, Tetrahedron_id>>& listed)
  {
    std::size_t flips = 0;
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for(const auto& entry : listed) {
      const Tetrahedron_id t = entry.second;
      if(!s_.tetrahedra[t].alive)
        continue;
      bool flipped = false;
      for(int e = 0; e < 6 && !flipped; ++e) {
        const auto v = s_.tetrahedra[t].v;
        flipped = flips_.try_edge_removal(v[std::size_t(edge[e][0])], v[std::size_t(edge[e][1])]);
      }
      for(int k = 0; k < 4 && !flipped; ++k)
        flipped = flips_.try_face_flip(t, k);
      flips += flipped;
    }
    return flips;
  }

  std::size_t flip_poor_tetrahedra() { return flip_around(tetrahedra_below(poor_quality)); }

  Fill_state<GT>& s_;
  Flips<GT> flips_;
  Smoothing<GT> smoothing_;
  Vertex_insertion<GT> insertion_;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_MESH_OPTIMIZATION_H
