// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The nesting level of the faces of a constrained triangulation: 0 outside
// every constraint loop, one more across each constraint (1 inside an outer
// loop, 2 in a hole, ...), by a flood from the infinite face. This is the
// polygon-with-holes marking of CGAL's Triangulation_2 manual; CGAL 5.5 has
// no function for it (mark_domain_in_triangulation came later).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_MARK_NESTING_LEVELS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_MARK_NESTING_LEVELS_H

#include <list>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Sets `level_of(f)` (an `int&` of face `f`'s info) to the nesting level of
/// every face of `cdt`, infinite faces included.
template <class Cdt, class Level_of>
void mark_nesting_levels(Cdt& cdt, Level_of level_of)
{
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    level_of(f) = -1;
  std::list<typename Cdt::Edge> border;
  const auto flood = [&](typename Cdt::Face_handle start, int level) {
    if(level_of(start) != -1)
      return;
    std::list<typename Cdt::Face_handle> queue{start};
    while(!queue.empty()) {
      const auto f = queue.front();
      queue.pop_front();
      if(level_of(f) != -1)
        continue;
      level_of(f) = level;
      for(int i = 0; i < 3; ++i) {
        const auto n = f->neighbor(i);
        if(level_of(n) != -1)
          continue;
        if(cdt.is_constrained(typename Cdt::Edge(f, i)))
          border.push_back(typename Cdt::Edge(f, i));
        else
          queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while(!border.empty()) {
    const auto e = border.front();
    border.pop_front();
    const auto n = e.first->neighbor(e.second);
    if(level_of(n) == -1)
      flood(n, level_of(e.first) + 1);
  }
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_MARK_NESTING_LEVELS_H
