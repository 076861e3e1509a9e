// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Retreat: when faces are stuck, delete the tetrahedra around them and let the
// front advance again into the larger hole. A stuck configuration is usually
// the result of earlier choices nearby, not of the boundary (Netgen's
// RemoveProblem does the same). Deleting only ever returns faces to the front,
// input faces included, so the boundary is never lost.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_RETREAT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_RETREAT_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Deletes the tetrahedra within `layers` vertex-neighbourhoods of the vertices of
/// `stuck` (live front faces). Returns the number deleted.
template <class GT>
std::size_t retreat_around(Fill_state<GT>& s, const std::vector<Face_id>& stuck, int layers)
{
  std::vector<char> in_zone(s.points.size(), 0);
  std::vector<Local_vertex> zone;
  for(Face_id f : stuck)
    for(Local_vertex u : s.front.face(f).v)
      if(!in_zone[u]) {
        in_zone[u] = 1;
        zone.push_back(u);
      }
  std::vector<char> doomed(s.tetrahedra.number_of_slots(), 0);
  std::vector<Tetrahedron_id> to_delete;
  for(int layer = 0; layer < layers; ++layer) {
    const std::size_t zone_size = zone.size();
    for(std::size_t i = 0; i < zone_size; ++i)
      for(Tetrahedron_id t : s.tetrahedra.around(zone[i]))
        if(!doomed[t]) {
          doomed[t] = 1;
          to_delete.push_back(t);
          for(Local_vertex u : s.tetrahedra[t].v)
            if(!in_zone[u]) {
              in_zone[u] = 1;
              zone.push_back(u);
            }
        }
  }
  std::sort(to_delete.begin(), to_delete.end()); // determinism
  for(Tetrahedron_id t : to_delete)
    s.remove_tetrahedron(t);
  return to_delete.size();
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_RETREAT_H
