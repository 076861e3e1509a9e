// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 3 of the quasinormals (paper section IV): the model normals of the
// surface nodes, Laplacian-smoothed with the normals of the B-rep edge and
// vertex nodes as boundary values.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_SMOOTH_SURFACE_NORMALS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_SMOOTH_SURFACE_NORMALS_H

#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>

#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

template <class K>
void smooth_surface_normals(const Viscous_surface<K>& vs, std::vector<typename K::Vector_3>& normals, int iterations,
                            double weight)
{
  using Vector_3 = typename K::Vector_3;
  const auto& mesh = vs.mesh();
  std::vector<std::size_t> free_nodes;
  for(auto v : mesh.vertices())
    if(vs.is_node[std::size_t(v)] && vs.surface.dimension(v) == 2)
      free_nodes.push_back(std::size_t(v));
  // neighbours over edges of viscous faces only: a node does not see across a junction
  std::vector<std::vector<std::size_t>> neighbors(free_nodes.size());
  for(std::size_t i = 0; i < free_nodes.size(); ++i) {
    const auto v = vs.vertex(free_nodes[i]);
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      const bool viscous_side = (!mesh.is_border(h) && vs.viscous(mesh.face(h))) ||
                                (!mesh.is_border(mesh.opposite(h)) && vs.viscous(mesh.face(mesh.opposite(h))));
      if(viscous_side)
        neighbors[i].push_back(std::size_t(mesh.source(h)));
    }
  }
  std::vector<Vector_3> updated(free_nodes.size());
  for(int it = 0; it < iterations; ++it) {
    for(std::size_t i = 0; i < free_nodes.size(); ++i) {
      Vector_3 sum(0, 0, 0);
      for(std::size_t j : neighbors[i])
        sum = sum + normals[j];
      const Vector_3& own = normals[free_nodes[i]];
      updated[i] = neighbors[i].empty() ? own
                                        : normalized(own * (1 - weight) + sum * (weight / double(neighbors[i].size())));
    }
    for(std::size_t i = 0; i < free_nodes.size(); ++i)
      normals[free_nodes[i]] = updated[i];
  }
}

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_SMOOTH_SURFACE_NORMALS_H
