// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 2 of the quasinormals (paper section IV): along each B-rep edge, the
// normals of its nodes split into an edge-tangent and an edge-normal part,
// each Laplacian-smoothed with the values at the B-rep vertices as boundary
// values (the edge-normal part in a frame that turns with the edge); along
// a sharp leading or trailing edge (two viscous surfaces
// meeting at a domain dihedral angle above the sharp edge angle) the tangent
// part is kept unchanged.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_SMOOTH_EDGE_NORMALS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_SMOOTH_EDGE_NORMALS_H

#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/junction_constraints.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

/// The nodes of each B-rep edge in arc-length order (surface vertex indices),
/// without its end vertices.
template <class K>
std::vector<std::vector<std::size_t>> edge_chains(const Viscous_surface<K>& vs)
{
  std::vector<std::vector<std::pair<double, std::size_t>>> sorted(vs.brep.number_of_edges());
  for(auto v : vs.mesh().vertices())
    if(vs.is_node[std::size_t(v)] && vs.surface.dimension(v) == 1) {
      const std::size_t e = std::size_t(vs.surface.entity(v));
      sorted[e].emplace_back(vs.brep.arc_length_on_edge(e, vs.point(v)), std::size_t(v));
    }
  std::vector<std::vector<std::size_t>> chains(sorted.size());
  for(std::size_t e = 0; e < sorted.size(); ++e) {
    std::sort(sorted[e].begin(), sorted[e].end());
    for(const auto& entry : sorted[e])
      chains[e].push_back(entry.second);
  }
  return chains;
}

/// The direction normal to edge `e` at `p` that its surfaces alone give: the
/// mean of the inward normals of its viscous surfaces, made tangent to the
/// one that is not inflated, without its part along the edge.
template <class K>
typename K::Vector_3 edge_normal_direction(const Viscous_surface<K>& vs, std::size_t e,
                                           typename Viscous_surface<K>::vertex_descriptor node,
                                           const typename K::Vector_3& tangent)
{
  using Vector_3 = typename K::Vector_3;
  const auto s = vs.brep.edge(e).surfaces;
  const auto& p = vs.point(node);
  Vector_3 sum(0, 0, 0);
  if(s[0] == s[1] && s[0] >= 0 && vs.is_viscous_patch[std::size_t(s[0])]) {
    // A crease inside one patch: the normals of the two faces along it at the node
    // (the closest point of the patch would see one side only).
    const auto& mesh = vs.mesh();
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(node), mesh))
      if(!mesh.is_border(h) && !mesh.is_border(mesh.opposite(h)) &&
         brep_edge_of_segment(vs.brep, vs.surface, mesh.source(h), mesh.target(h)) == int(e)) {
        sum = vs.inward_normal_seen_from(h) + vs.inward_normal_seen_from(mesh.prev(mesh.opposite(h)));
        return normalized(sum - tangent * CGAL::to_double(sum * tangent));
      }
  }
  int fixed = -1;
  for(Patch_id surface : {s[0], s[1]}) {
    if(surface < 0)
      continue;
    if(vs.is_viscous_patch[std::size_t(surface)])
      sum = sum - vs.brep.normal(std::size_t(surface), p);
    else
      fixed = surface;
  }
  if(fixed >= 0) {
    const Vector_3 m = vs.brep.normal(std::size_t(fixed), p);
    sum = sum - m * CGAL::to_double(sum * m);
  }
  return normalized(sum - tangent * CGAL::to_double(sum * tangent));
}

/// Smooths the normals of the nodes on B-rep edges. The edge-normal part is
/// smoothed as its two coordinates in a frame that turns with the edge
/// (the edge-normal direction of the surfaces and its cross product with the
/// tangent), not as a vector: averaging vectors around a curved edge would
/// shorten the part that turns with it and tilt the normals.
template <class K>
void smooth_edge_normals(const Viscous_surface<K>& vs, const std::vector<Junction_constraint>& constraints,
                         std::vector<typename K::Vector_3>& normals, int iterations, double weight,
                         double sharp_edge_angle)
{
  using Vector_3 = typename K::Vector_3;
  const auto chains = edge_chains(vs);
  for(std::size_t e = 0; e < chains.size(); ++e) {
    const auto& chain = chains[e];
    if(chain.empty())
      continue;
    const auto& edge = vs.brep.edge(e);
    // the chain with its ends: B-rep vertices (fixed) or, for a loop, wrapped around
    std::vector<long> nodes; // surface vertex index, -1 for a missing end
    const auto end_node = [&](int brep_vertex) -> long {
      if(brep_vertex < 0)
        return -1;
      const int m = vs.mesh_vertex_of_brep_vertex[std::size_t(brep_vertex)];
      return m >= 0 && vs.is_node[std::size_t(m)] ? long(m) : -1;
    };
    const bool loop = edge.closed || edge.start_vertex < 0;
    nodes.push_back(loop ? long(chain.back()) : end_node(edge.start_vertex));
    for(std::size_t v : chain)
      nodes.push_back(long(v));
    nodes.push_back(loop ? long(chain.front()) : end_node(edge.end_vertex));

    const std::size_t n = nodes.size();
    // per position: tangent t, frame (u, w) of the normal plane, and the coordinates (c; a, b)
    std::vector<Vector_3> t(n, Vector_3(0, 0, 0)), u(n, Vector_3(0, 0, 0)), w(n, Vector_3(0, 0, 0));
    std::vector<double> c(n, 0), a(n, 0), b(n, 0);
    const auto split = [&](std::size_t i) {
      const Vector_3& value = normals[std::size_t(nodes[i])];
      c[i] = CGAL::to_double(value * t[i]);
      a[i] = CGAL::to_double(value * u[i]);
      b[i] = CGAL::to_double(value * w[i]);
    };
    for(std::size_t i = 0; i < n; ++i) {
      if(nodes[i] < 0)
        continue;
      const auto& p = vs.point(vs.vertex(std::size_t(nodes[i])));
      t[i] = vs.brep.tangent(e, p);
      const bool end = i == 0 || i + 1 == n;
      const Vector_3& own = normals[std::size_t(nodes[i])];
      // inner nodes: their own first estimate; vertices: what the edge's surfaces give there
      u[i] = end && !loop ? edge_normal_direction(vs, e, vs.vertex(std::size_t(nodes[i])), t[i])
                          : normalized(own - t[i] * CGAL::to_double(own * t[i]));
      if(CGAL::to_double(u[i].squared_length()) == 0)
        u[i] = normalized(own - t[i] * CGAL::to_double(own * t[i]));
      w[i] = CGAL::cross_product(t[i], u[i]);
      split(i);
    }
    const auto s = edge.surfaces;
    const bool keep_tangent = s[0] >= 0 && s[1] >= 0 && vs.is_viscous_patch[std::size_t(s[0])] &&
                              vs.is_viscous_patch[std::size_t(s[1])] && edge.max_dihedral_angle > sharp_edge_angle;
    for(int it = 0; it < iterations; ++it) {
      std::vector<double> new_c = c, new_a = a, new_b = b;
      for(std::size_t i = 1; i + 1 < n; ++i) {
        double c_sum = 0, a_sum = 0, b_sum = 0;
        int count = 0;
        for(std::size_t j : {i - 1, i + 1})
          if(nodes[j] >= 0) {
            c_sum += c[j];
            a_sum += a[j];
            b_sum += b[j];
            ++count;
          }
        if(count == 0)
          continue;
        if(!keep_tangent)
          new_c[i] = (1 - weight) * c[i] + weight * c_sum / count;
        new_a[i] = (1 - weight) * a[i] + weight * a_sum / count;
        new_b[i] = (1 - weight) * b[i] + weight * b_sum / count;
      }
      for(std::size_t i = 1; i + 1 < n; ++i) {
        const std::size_t v = std::size_t(nodes[i]);
        const Vector_3 value = normalized(t[i] * new_c[i] + u[i] * new_a[i] + w[i] * new_b[i]);
        normals[v] = constrain_normal(vs.brep, constraints[v], vs.point(vs.vertex(v)), value);
        split(i);
      }
      if(loop) { // the wrapped ends are the chain's own last and first nodes
        c.front() = c[n - 2], a.front() = a[n - 2], b.front() = b[n - 2];
        c.back() = c[1], a.back() = a[1], b.back() = b[1];
      }
    }
  }
}

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_SMOOTH_EDGE_NORMALS_H
