// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A last correction of the quasinormals (beyond the paper): the model normals
// are smooth, but the first prism over a face is positive only if the normals
// of its three nodes point to the domain side of the flat face. In narrow
// concave wedges on a coarse triangulation the smooth normal can miss that
// cone; such a normal is moved, by cyclic projections onto the half-spaces
// of its faces, until it makes a margin with each of them.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_MAKE_NORMALS_VISIBLE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_MAKE_NORMALS_VISIBLE_H

#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/junction_constraints.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

/// Moves the normals that make less than half the achievable margin with a
/// viscous face around them (the margin of the faces' mean normal); returns
/// how many moved.
template <class K>
std::size_t make_normals_visible(const Viscous_surface<K>& vs, const std::vector<Junction_constraint>& constraints,
                                 std::vector<typename K::Vector_3>& normals)
{
  using Vector_3 = typename K::Vector_3;
  const auto& mesh = vs.mesh();
  std::size_t moved = 0;
  std::vector<Vector_3> face_normals;
  for(auto v : mesh.vertices()) {
    if(!vs.is_node[std::size_t(v)])
      continue;
    face_normals.clear();
    Vector_3 mean(0, 0, 0);
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if(mesh.is_border(h) || !vs.viscous(mesh.face(h)))
        continue;
      const auto& a = mesh.point(mesh.source(h));
      const auto& b = mesh.point(mesh.target(h));
      const auto& c = mesh.point(mesh.target(mesh.next(h)));
      const Vector_3 n = -normalized(CGAL::cross_product(b - a, c - a)); // into the domain
      face_normals.push_back(n);
      mean = mean + n * vs.corner_angle(h);
    }
    mean = constrain_normal(vs.brep, constraints[std::size_t(v)], vs.point(v), normalized(mean));
    double achievable = 1;
    for(const Vector_3& f : face_normals)
      achievable = (std::min)(achievable, CGAL::to_double(mean * f));
    if(!(achievable > 0))
      continue; // no simple visible direction: leave the smooth normal to the prism checks
    const double target = 0.5 * achievable;
    Vector_3 n = normals[std::size_t(v)];
    const auto margin = [&](const Vector_3& d) {
      double m = 1;
      for(const Vector_3& f : face_normals)
        m = (std::min)(m, CGAL::to_double(d * f));
      return m;
    };
    if(margin(n) >= target)
      continue;
    for(int it = 0; it < 100 && margin(n) < target; ++it)
      for(const Vector_3& f : face_normals) {
        const double d = CGAL::to_double(n * f);
        if(d < target)
          n = constrain_normal(vs.brep, constraints[std::size_t(v)], vs.point(v),
                               normalized(n + f * (1.01 * (target - d))));
      }
    normals[std::size_t(v)] = margin(n) >= target ? n : mean;
    ++moved;
  }
  return moved;
}

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_MAKE_NORMALS_VISIBLE_H
