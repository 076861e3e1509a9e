// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Smooth normals of the reference mesh, one per face corner: the
// angle-weighted average of the face normals in the fan around the vertex
// that contains the corner, the fan stopping at feature edges. A vertex on a
// sharp edge thus has one normal per side, and the normal interpolated
// inside a face (Phong-like) is smooth across smooth edges and keeps the
// crease at sharp ones.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_CORNER_NORMALS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_CORNER_NORMALS_H

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Returns, for each halfedge `h` with a face, the unit normal of the corner
/// of `face(h)` at `target(h)`; `is_feature_edge[e]` stops the fans.
template <class K>
std::vector<typename K::Vector_3> corner_normals(const CGAL::Surface_mesh<typename K::Point_3>& mesh,
                                                 const std::vector<int>& edge_of_mesh_edge)
{
  using Vector_3 = typename K::Vector_3;
  using halfedge_descriptor = typename CGAL::Surface_mesh<typename K::Point_3>::Halfedge_index;
  std::vector<Vector_3> normals(mesh.number_of_halfedges(), Vector_3(0, 0, 0));

  auto weighted_normal = [&](halfedge_descriptor h) { // face normal times the corner angle at target(h)
    const auto& p = mesh.point(mesh.source(h));
    const auto& q = mesh.point(mesh.target(h));
    const auto& r = mesh.point(mesh.target(mesh.next(h)));
    Vector_3 n = CGAL::cross_product(q - p, r - p);
    const double length = std::sqrt(CGAL::to_double(n.squared_length()));
    const double angle = CGAL::to_double(CGAL::approximate_angle(p, q, r)) * (CGAL_PI / 180); // at q, in radians
    return length > 0 ? n * (angle / length) : Vector_3(0, 0, 0);
  };
  auto is_feature = [&](halfedge_descriptor h) { return edge_of_mesh_edge[std::size_t(mesh.edge(h))] >= 0; };

  for(auto v : mesh.vertices()) {
    const halfedge_descriptor start = mesh.halfedge(v); // a halfedge pointing to v
    // Start each fan just after a feature edge (or anywhere if there is none).
    halfedge_descriptor first = start;
    bool has_feature = false;
    for(auto h : CGAL::halfedges_around_target(start, mesh))
      if(is_feature(h)) {
        first = h;
        has_feature = true;
        break;
      }
    // Walk around v: h points to v; the next incoming halfedge is opposite(next(h)).
    halfedge_descriptor h = first;
    std::vector<halfedge_descriptor> fan;
    Vector_3 sum(0, 0, 0);
    auto close_fan = [&]() {
      const double length = std::sqrt(CGAL::to_double(sum.squared_length()));
      for(halfedge_descriptor c : fan)
        normals[std::size_t(c)] = length > 0 ? sum / length : Vector_3(0, 0, 0);
      fan.clear();
      sum = Vector_3(0, 0, 0);
    };
    do {
      if(!mesh.is_border(h)) {
        fan.push_back(h);
        sum = sum + weighted_normal(h);
      }
      h = mesh.opposite(mesh.next(h));
      if(has_feature && is_feature(h))
        close_fan();
    } while(h != first);
    close_fan();
  }
  return normals;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_CORNER_NORMALS_H
