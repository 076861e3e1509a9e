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
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

/// Stage 1 at a B-rep vertex node. `sharp_edge_angle` (degrees): a B-rep edge
/// between two viscous sides whose domain dihedral angle exceeds it is a
/// sharp leading or trailing edge (a knife edge seen from the fluid), also
/// when both sides belong to one patch. Fig. 7: n1 is the angle-weighted
/// average of the sides away from sharp edges, n2 the mean of the two side
/// normals of each sharp edge, and the node normal the mean of n1 and n2.
template <class K>
typename K::Vector_3 vertex_normal(const Viscous_surface<K>& vs, typename Viscous_surface<K>::vertex_descriptor v,
                                   double sharp_edge_angle)
{
  using Vector_3 = typename K::Vector_3;
  const auto& mesh = vs.mesh();
  std::vector<std::pair<typename Viscous_surface<K>::halfedge_descriptor, int>> side_of;
  const auto sides = vs.sides_around(v, &side_of);
  std::vector<bool> at_sharp_edge(sides.size(), false);
  Vector_3 edge_part(0, 0, 0); // n2 of Fig. 7, summed over the sharp edges at the vertex
  for(const auto& [h, side] : side_of) {
    if(side < 0 || !vs.on_brep_edge(h) || mesh.is_border(mesh.opposite(h)))
      continue;
    // the side across edge(h): the face of opposite(h) is the previous face of the fan
    const auto o = mesh.opposite(h);
    int other = -1;
    for(const auto& [g, side_g] : side_of)
      if(mesh.face(g) == mesh.face(o))
        other = side_g;
    if(other < 0 || other == side)
      continue;
    const int e = brep_edge_of_segment(vs.brep, vs.surface, mesh.source(h), mesh.target(h));
    if(e < 0 || !(vs.brep.dihedral_angle(std::size_t(e), vs.point(v)) > sharp_edge_angle))
      continue;
    edge_part = edge_part + normalized(normalized(sides[std::size_t(side)].normal_sum) +
                                       normalized(sides[std::size_t(other)].normal_sum));
    at_sharp_edge[std::size_t(side)] = at_sharp_edge[std::size_t(other)] = true;
  }
  Vector_3 rest(0, 0, 0); // n1: the angle-weighted average of the other sides
  for(std::size_t i = 0; i < sides.size(); ++i)
    if(!at_sharp_edge[i])
      rest = rest + sides[i].normal_sum; // the sum is already weighted by the corner angles
  if(CGAL::to_double(edge_part.squared_length()) == 0)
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
      // (the two sides of a crease inside one patch too)
      Vector_3 sum(0, 0, 0);
      for(const auto& side : vs.sides_around(v))
        sum = sum + normalized(side.normal_sum);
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
