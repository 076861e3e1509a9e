// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a finished quasinormal field looks like: the largest angle between
// neighbouring normals (smoothness) and the nodes whose normal leaves the
// domain through one of their own faces (exact orientation test).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_NORMAL_FIELD_STATISTICS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_NORMAL_FIELD_STATISTICS_H

#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

template <class K>
void measure_normal_field(const Viscous_surface<K>& vs, Quasinormal_field<K>& field)
{
  const auto& mesh = vs.mesh();
  field.max_neighbor_angle = 0;
  field.number_of_invisible_normals = 0;
  for(auto f : mesh.faces()) {
    if(!vs.viscous(f))
      continue;
    for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto& a = field.normals[std::size_t(mesh.source(h))];
      const auto& b = field.normals[std::size_t(mesh.target(h))];
      field.max_neighbor_angle = (std::max)(field.max_neighbor_angle, CGAL::to_double(CGAL::approximate_angle(a, b)));
    }
  }
  for(auto v : mesh.vertices()) {
    if(!vs.is_node[std::size_t(v)])
      continue;
    const auto& p = vs.point(v);
    bool visible = true;
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if(mesh.is_border(h) || !vs.viscous(mesh.face(h)))
        continue;
      const auto& a = mesh.point(mesh.source(h));
      const auto& c = mesh.point(mesh.target(mesh.next(h)));
      const double length = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, p)));
      // the face (source, target, next) is oriented out of the domain: the
      // tip must lie on its negative side
      if(CGAL::orientation(a, p, c, p + field.normals[std::size_t(v)] * length) != CGAL::NEGATIVE)
        visible = false;
    }
    if(!visible)
      ++field.number_of_invisible_normals;
  }
}

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_NORMAL_FIELD_STATISTICS_H
