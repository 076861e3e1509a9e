// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which B-rep edge a mesh edge of a classified surface runs along: a query of
// the B-rep and the classification, used by the surface stage (its angle
// pass keeps those edges) and by the quasinormals (their edge smoothing).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_EDGE_OF_SEGMENT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_EDGE_OF_SEGMENT_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The B-rep edge that mesh edge `(a, b)` runs along, or -1: both ends on it
/// (its inner vertices or its end vertices) and, for a crease inside one
/// surface, its midpoint near the polyline (not a chord across the surface).
template <class K>
int brep_edge_of_segment(const Brep<K>& brep, const Classified_surface_mesh<K>& out,
                         typename Classified_surface_mesh<K>::vertex_descriptor a,
                         typename Classified_surface_mesh<K>::vertex_descriptor b)
{
  auto edges_of = [&](typename Classified_surface_mesh<K>::vertex_descriptor v, std::array<int, 2>& single) {
    const int d = out.dimension(v), i = out.entity(v);
    if(d == 1) {
      single = {{i, -1}};
      return true;
    }
    return false;
  };
  const auto& mesh = out.mesh();
  std::vector<int> candidates;
  std::array<int, 2> ea{{-1, -1}}, eb{{-1, -1}};
  const bool a_on_edge = edges_of(a, ea), b_on_edge = edges_of(b, eb);
  if(a_on_edge && b_on_edge) {
    if(ea[0] == eb[0])
      candidates.push_back(ea[0]);
  } else if(a_on_edge || b_on_edge) {
    const int e = a_on_edge ? ea[0] : eb[0];
    const auto other = a_on_edge ? b : a;
    if(out.dimension(other) == 0 &&
       (brep.edge(std::size_t(e)).start_vertex == out.entity(other) || brep.edge(std::size_t(e)).end_vertex == out.entity(other)))
      candidates.push_back(e);
  } else if(out.dimension(a) == 0 && out.dimension(b) == 0) {
    for(std::size_t e : brep.vertex(std::size_t(out.entity(a))).edges) {
      const auto& edge = brep.edge(e);
      if((edge.start_vertex == out.entity(a) && edge.end_vertex == out.entity(b)) ||
         (edge.start_vertex == out.entity(b) && edge.end_vertex == out.entity(a)))
        candidates.push_back(int(e));
    }
  }
  const auto m = CGAL::midpoint(mesh.point(a), mesh.point(b));
  const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(a), mesh.point(b))));
  int best = -1;
  double best_distance = 0.25 * l; // farther: a chord across a surface, not a piece of the edge
  for(int e : candidates) {
    const double d =
      std::sqrt(CGAL::to_double(CGAL::squared_distance(brep.closest_point_on_edge(std::size_t(e), m), m)));
    if(d <= best_distance) {
      best_distance = d;
      best = e;
    }
  }
  return best;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_EDGE_OF_SEGMENT_H
