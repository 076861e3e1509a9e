// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology of the discrete B-rep, found on the reference triangle mesh in
// linear time (paper section II.A: surfaces, edges, vertices):
// - feature edges: patch boundaries, mesh borders, and creases whose face
//   normals deviate by more than the sharp angle;
// - B-rep vertices: reference vertices where the number of feature edges is
//   not two, where the feature line turns by more than the corner angle, or
//   where the pair of surfaces along it changes;
// - B-rep edges: the chains of feature edges between B-rep vertices (closed
//   loops without any vertex stay closed edges).
// Convexity along a feature edge is decided by the exact orientation
// predicate; the angles themselves are computed in doubles.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BUILD_BREP_TOPOLOGY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BUILD_BREP_TOPOLOGY_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
/// The shape of a B-rep edge, seen from the domain (the side the surface
/// normals point away from).
enum class Edge_convexity {
  flat,    ///< the two surfaces are coplanar all along the edge (domain angle 180 degrees)
  convex,  ///< the wall bulges into the domain: domain angle above 180 degrees (a body's outer corner)
  concave, ///< the domain angle is below 180 degrees (a corner inside a duct): prism layers converge there
  mixed    ///< convex in places and concave in others
};

inline const char* to_string(Edge_convexity c)
{
  switch(c) {
  case Edge_convexity::flat: return "flat";
  case Edge_convexity::convex: return "convex";
  case Edge_convexity::concave: return "concave";
  default: return "mixed";
  }
}

namespace internal {

template <class Point_3>
struct Brep_topology
{
  using Mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;

  struct Edge
  {
    /// Reference halfedges of the chain, in order; the left surface is on their face side.
    std::vector<halfedge_descriptor> halfedges;
    std::array<Patch_id, 2> surfaces{{-1, -1}};
    int start_vertex = -1, end_vertex = -1; ///< B-rep vertices (-1 for a closed edge)
    bool closed = false;
  };

  std::vector<vertex_descriptor> corner_vertices;
  std::vector<Edge> edges;
  /// Per reference vertex: B-rep dimension (0, 1, 2) and entity index.
  std::vector<int> vertex_dimension;
  std::vector<int> vertex_entity;
  /// Per reference edge: the B-rep edge it belongs to, or -1.
  std::vector<int> edge_of_mesh_edge;
};

/// The patch on the face side of `h`, -1 on a border.
template <class Mesh, class PatchMap>
Patch_id face_patch(const Mesh& mesh, const PatchMap& patches, typename Mesh::Halfedge_index h)
{
  return mesh.is_border(h) ? Patch_id(-1) : get(patches, mesh.face(h));
}

/// Angle in degrees between the normals of the two faces along `h` (0 for coplanar).
template <class K, class Mesh>
double normal_deviation_in_degrees(const Mesh& mesh, typename Mesh::Halfedge_index h)
{
  const auto& p = mesh.point(mesh.source(h));
  const auto& q = mesh.point(mesh.target(h));
  const auto& r = mesh.point(mesh.target(mesh.next(h)));
  const auto ho = mesh.opposite(h);
  const auto& s = mesh.point(mesh.target(mesh.next(ho)));
  const typename K::Vector_3 n1 = CGAL::cross_product(q - p, r - p);
  const typename K::Vector_3 n2 = CGAL::cross_product(p - q, s - q);
  return CGAL::to_double(CGAL::approximate_angle(n1, n2));
}

/// Dihedral angle in degrees measured through the domain along `h` (180 when flat);
/// the side is decided by the exact orientation predicate.
template <class K, class Mesh>
double domain_dihedral_angle_in_degrees(const Mesh& mesh, typename Mesh::Halfedge_index h)
{
  const auto& p = mesh.point(mesh.source(h));
  const auto& q = mesh.point(mesh.target(h));
  const auto& r = mesh.point(mesh.target(mesh.next(h)));
  const auto& s = mesh.point(mesh.target(mesh.next(mesh.opposite(h))));
  const double deviation = normal_deviation_in_degrees<K>(mesh, h);
  // s on the side the normal of (p,q,r) points to: the surface folds away from the domain.
  switch(CGAL::orientation(p, q, r, s)) {
  case CGAL::POSITIVE: return 180.0 + deviation;
  case CGAL::NEGATIVE: return 180.0 - deviation;
  default: return 180.0;
  }
}

template <class K, class Mesh, class PatchMap>
Brep_topology<typename K::Point_3> build_brep_topology(const Mesh& mesh, const PatchMap& patches,
                                                       double sharp_angle_in_degrees, double corner_angle_in_degrees)
{
  using Topology = Brep_topology<typename K::Point_3>;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using vertex_descriptor = typename Mesh::Vertex_index;
  Topology topology;
  const std::size_t nv = mesh.number_of_vertices(), ne = mesh.number_of_edges();

  std::vector<bool> is_feature(ne, false);
  for(auto e : mesh.edges()) {
    const halfedge_descriptor h = mesh.halfedge(e);
    const halfedge_descriptor o = mesh.opposite(h);
    if(mesh.is_border(h) || mesh.is_border(o) || get(patches, mesh.face(h)) != get(patches, mesh.face(o)) ||
       normal_deviation_in_degrees<K>(mesh, h) > sharp_angle_in_degrees)
      is_feature[std::size_t(e)] = true;
  }

  // Feature halfedges leaving each vertex.
  std::vector<std::vector<halfedge_descriptor>> outgoing(nv);
  for(auto e : mesh.edges())
    if(is_feature[std::size_t(e)]) {
      const halfedge_descriptor h = mesh.halfedge(e);
      outgoing[std::size_t(mesh.source(h))].push_back(h);
      outgoing[std::size_t(mesh.target(h))].push_back(mesh.opposite(h));
    }

  auto surface_pair = [&](halfedge_descriptor h) {
    return std::array<Patch_id, 2>{{face_patch(mesh, patches, h), face_patch(mesh, patches, mesh.opposite(h))}};
  };
  auto turn_angle = [&](halfedge_descriptor in, halfedge_descriptor out) {
    const auto d1 = mesh.point(mesh.target(in)) - mesh.point(mesh.source(in));
    const auto d2 = mesh.point(mesh.target(out)) - mesh.point(mesh.source(out));
    return CGAL::to_double(CGAL::approximate_angle(d1, d2));
  };

  topology.vertex_dimension.assign(nv, 2);
  topology.vertex_entity.assign(nv, -1);
  std::vector<int> corner_of(nv, -1);
  for(vertex_descriptor v : mesh.vertices()) {
    const auto& out = outgoing[std::size_t(v)];
    bool corner = !out.empty() && out.size() != 2;
    if(out.size() == 2) {
      const halfedge_descriptor in = mesh.opposite(out[0]);
      corner = turn_angle(in, out[1]) > corner_angle_in_degrees || surface_pair(in) != surface_pair(out[1]);
    }
    if(corner) {
      corner_of[std::size_t(v)] = int(topology.corner_vertices.size());
      topology.vertex_dimension[std::size_t(v)] = 0;
      topology.vertex_entity[std::size_t(v)] = int(topology.corner_vertices.size());
      topology.corner_vertices.push_back(v);
    }
  }

  // Chains between corners, then the remaining closed loops.
  topology.edge_of_mesh_edge.assign(ne, -1);
  auto walk = [&](halfedge_descriptor first) {
    typename Topology::Edge edge;
    edge.surfaces = surface_pair(first);
    const int index = int(topology.edges.size());
    halfedge_descriptor h = first;
    while(true) {
      edge.halfedges.push_back(h);
      topology.edge_of_mesh_edge[std::size_t(mesh.edge(h))] = index;
      const vertex_descriptor t = mesh.target(h);
      if(corner_of[std::size_t(t)] >= 0) {
        edge.end_vertex = corner_of[std::size_t(t)];
        break;
      }
      const auto& out = outgoing[std::size_t(t)]; // exactly two: the way back and the way on
      const halfedge_descriptor next = out[0] == mesh.opposite(h) ? out[1] : out[0];
      if(next == first) {
        edge.closed = true;
        break;
      }
      topology.vertex_dimension[std::size_t(t)] = 1;
      topology.vertex_entity[std::size_t(t)] = index;
      h = next;
    }
    edge.start_vertex = corner_of[std::size_t(mesh.source(first))];
    if(edge.closed) { // the start vertex of a loop lies on the edge too
      topology.vertex_dimension[std::size_t(mesh.source(first))] = 1;
      topology.vertex_entity[std::size_t(mesh.source(first))] = index;
    }
    topology.edges.push_back(std::move(edge));
  };
  for(vertex_descriptor v : topology.corner_vertices)
    for(halfedge_descriptor h : outgoing[std::size_t(v)])
      if(topology.edge_of_mesh_edge[std::size_t(mesh.edge(h))] < 0)
        walk(h);
  for(auto e : mesh.edges())
    if(is_feature[std::size_t(e)] && topology.edge_of_mesh_edge[std::size_t(e)] < 0)
      walk(mesh.halfedge(e));

  // Surface vertices: the patch of any incident face (one patch: no feature edge around).
  for(vertex_descriptor v : mesh.vertices())
    if(topology.vertex_dimension[std::size_t(v)] == 2) {
      for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
        if(!mesh.is_border(h)) {
          topology.vertex_entity[std::size_t(v)] = get(patches, mesh.face(h));
          break;
        }
    }
  return topology;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BUILD_BREP_TOPOLOGY_H
