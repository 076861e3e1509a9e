// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The first estimates of the quasinormals from the solid model (paper
// section IV): at B-rep vertices the angle-weighted average of the adjacent
// surface normals, with the modified rule of Fig. 7 at sharp leading and
// trailing edges (final values: the boundary values of the edge stage); at
// nodes on B-rep edges the average of the two adjacent surface normals; at
// surface nodes the model normal.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_INITIAL_NORMALS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_INITIAL_NORMALS_H

#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>

#include <algorithm>
#include <map>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

/// Angle-weighted model normal of each viscous patch around `v`, by patch.
template <class K>
std::map<Patch_id, typename K::Vector_3> patch_normals_around(const Viscous_surface<K>& vs,
                                                             typename Viscous_surface<K>::vertex_descriptor v)
{
  using Vector_3 = typename K::Vector_3;
  const auto& mesh = vs.mesh();
  std::map<Patch_id, Vector_3> sums;
  for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
    if(mesh.is_border(h) || !vs.viscous(mesh.face(h)))
      continue;
    const Patch_id p = vs.surface.patch(mesh.face(h));
    const Vector_3 n = vs.inward_normal_seen_from(h) * vs.corner_angle(h);
    auto found = sums.find(p);
    if(found == sums.end())
      sums.emplace(p, n);
    else
      found->second = found->second + n;
  }
  return sums;
}

/// Stage 1 at a B-rep vertex node. `sharp_edge_angle` (degrees): a B-rep edge
/// between two viscous surfaces whose domain dihedral angle exceeds it is a
/// sharp leading or trailing edge (a knife edge seen from the fluid).
template <class K>
typename K::Vector_3 vertex_normal(const Viscous_surface<K>& vs, typename Viscous_surface<K>::vertex_descriptor v,
                                   double sharp_edge_angle)
{
  using Vector_3 = typename K::Vector_3;
  const auto sums = patch_normals_around(vs, v);
  const auto& brep_vertex = vs.brep.vertex(std::size_t(vs.surface.entity(v)));
  std::vector<Patch_id> sharp_surfaces;
  Vector_3 edge_part(0, 0, 0); // n2 of Fig. 7: the average of the two surface normals of each sharp edge
  for(std::size_t e : brep_vertex.edges) {
    const auto& edge = vs.brep.edge(e);
    const auto s = edge.surfaces;
    if(s[0] < 0 || s[1] < 0 || s[0] == s[1] || !vs.is_viscous_patch[std::size_t(s[0])] ||
       !vs.is_viscous_patch[std::size_t(s[1])])
      continue;
    if(!(vs.brep.dihedral_angle(e, vs.point(v)) > sharp_edge_angle))
      continue;
    const auto a = sums.find(s[0]), b = sums.find(s[1]);
    if(a == sums.end() || b == sums.end())
      continue;
    edge_part = edge_part + normalized(normalized(a->second) + normalized(b->second));
    sharp_surfaces.push_back(s[0]);
    sharp_surfaces.push_back(s[1]);
  }
  Vector_3 rest(0, 0, 0); // n1: the angle-weighted average of the other surfaces
  for(const auto& [patch, sum] : sums)
    if(std::find(sharp_surfaces.begin(), sharp_surfaces.end(), patch) == sharp_surfaces.end())
      rest = rest + sum; // the sum is already weighted by the corner angles
  if(sharp_surfaces.empty())
    return normalized(rest);
  if(CGAL::to_double(rest.squared_length()) == 0)
    return normalized(edge_part);
  return normalized(normalized(rest) + normalized(edge_part));
}

/// The estimate at every node before smoothing (indexed by surface vertex).
template <class K>
std::vector<typename K::Vector_3> initial_normals(const Viscous_surface<K>& vs, double sharp_edge_angle)
{
  using Vector_3 = typename K::Vector_3;
  const auto& mesh = vs.mesh();
  std::vector<Vector_3> normals(mesh.number_of_vertices(), Vector_3(0, 0, 0));
  for(auto v : mesh.vertices()) {
    if(!vs.is_node[std::size_t(v)])
      continue;
    const int dimension = vs.surface.dimension(v);
    Vector_3 n(0, 0, 0);
    if(dimension == 0) {
      n = vertex_normal(vs, v, sharp_edge_angle);
    } else if(dimension == 1) {
      // the average of the two surface normals, each side counting the same
      Vector_3 sum(0, 0, 0);
      for(const auto& [patch, s] : patch_normals_around(vs, v)) {
        (void)patch;
        sum = sum + normalized(s);
      }
      n = normalized(sum);
    } else {
      n = -vs.brep.normal(std::size_t(vs.surface.entity(v)), vs.point(v));
    }
    if(CGAL::to_double(n.squared_length()) == 0)
      throw Meshing_error("quasinormals: the surface normals around the node at " + describe_point(vs.point(v)) +
                          " cancel out (a surface folded onto itself)");
    normals[std::size_t(v)] = n;
  }
  return normals;
}

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_INITIAL_NORMALS_H
