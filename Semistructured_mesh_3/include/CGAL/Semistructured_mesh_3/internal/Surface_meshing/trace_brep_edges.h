// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Classifies the vertices of a surface mesh on a B-rep from its feature
// edges: the chains of feature edges between corner vertices are matched to
// the B-rep edges (same end vertices, same surfaces on both sides, nearest
// polyline), which also checks that every B-rep edge survived meshing as
// exactly one chain of mesh edges.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_TRACE_BREP_EDGES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_TRACE_BREP_EDGES_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// `is_feature(e)` tells the feature edges of `out.mesh()`; `corner_of[v]` is
/// the B-rep vertex of a mesh vertex, or -1. Classifies every vertex of `out`
/// and throws `Meshing_error` if the feature chains do not match the B-rep
/// edges one to one.
template <class K, class IsFeature, class CornerOf>
void classify_by_feature_chains(const Brep<K>& brep, Classified_surface_mesh<K>& out, const IsFeature& is_feature,
                                const CornerOf& corner_of)
{
  using Mesh = typename Classified_surface_mesh<K>::Mesh;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  const Mesh& mesh = out.mesh();
  std::vector<std::vector<halfedge_descriptor>> outgoing(mesh.number_of_vertices());
  for(auto e : mesh.edges())
    if(is_feature(e)) {
      const auto h = mesh.halfedge(e);
      outgoing[std::size_t(mesh.source(h))].push_back(h);
      outgoing[std::size_t(mesh.target(h))].push_back(mesh.opposite(h));
    }
  for(auto v : mesh.vertices()) {
    const int corner = corner_of(v);
    const std::size_t degree = outgoing[std::size_t(v)].size();
    if(corner >= 0)
      out.classify(v, Brep_dimension::vertex, corner);
    else if(degree == 0) {
      const auto h = mesh.halfedge(v);
      out.classify(v, Brep_dimension::surface, out.patch(mesh.face(mesh.is_border(h) ? mesh.opposite(h) : h)));
    } else if(degree != 2)
      throw Meshing_error("surface meshing: vertex at (" + std::to_string(mesh.point(v).x()) + ", " +
                          std::to_string(mesh.point(v).y()) + ", " + std::to_string(mesh.point(v).z()) + ") has " +
                          std::to_string(degree) + " feature edges but is no B-rep vertex");
  }

  auto surface_pair = [&](halfedge_descriptor h) {
    const auto o = mesh.opposite(h);
    return std::array<Patch_id, 2>{{mesh.is_border(h) ? Patch_id(-1) : out.patch(mesh.face(h)),
                                    mesh.is_border(o) ? Patch_id(-1) : out.patch(mesh.face(o))}};
  };
  std::vector<bool> visited(mesh.number_of_edges(), false);
  std::vector<int> chains_of_edge(brep.number_of_edges(), 0);
  auto trace = [&](halfedge_descriptor first) {
    std::vector<halfedge_descriptor> chain;
    halfedge_descriptor h = first;
    while(true) {
      chain.push_back(h);
      visited[std::size_t(mesh.edge(h))] = true;
      if(corner_of(mesh.target(h)) >= 0)
        break;
      const auto& out_h = outgoing[std::size_t(mesh.target(h))];
      const halfedge_descriptor next = out_h[0] == mesh.opposite(h) ? out_h[1] : out_h[0];
      if(next == first)
        break;
      h = next;
    }
    const int c0 = corner_of(mesh.source(first)), c1 = corner_of(mesh.target(chain.back()));
    const auto pair = surface_pair(first);
    // The middle of the chain decides between B-rep edges with the same ends.
    const auto middle = chain[chain.size() / 2];
    const auto probe = CGAL::midpoint(mesh.point(mesh.source(middle)), mesh.point(mesh.target(middle)));
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < brep.number_of_edges(); ++i) {
      const auto& e = brep.edge(i);
      const bool forward = e.start_vertex == c0 && e.end_vertex == c1 && e.surfaces == pair;
      const bool backward =
        e.start_vertex == c1 && e.end_vertex == c0 && e.surfaces[0] == pair[1] && e.surfaces[1] == pair[0];
      if(!forward && !backward)
        continue;
      const double d = CGAL::to_double(CGAL::squared_distance(brep.closest_point_on_edge(i, probe), probe));
      if(d < best_distance) {
        best_distance = d;
        best = int(i);
      }
    }
    if(best < 0)
      throw Meshing_error("surface meshing: a chain of feature edges near (" + std::to_string(probe.x()) + ", " +
                          std::to_string(probe.y()) + ", " + std::to_string(probe.z()) +
                          ") matches no B-rep edge (between surfaces " + std::to_string(pair[0]) + " and " +
                          std::to_string(pair[1]) + ")");
    ++chains_of_edge[std::size_t(best)];
    for(std::size_t k = 0; k < chain.size(); ++k) {
      const auto v = mesh.target(chain[k]);
      if(corner_of(v) < 0)
        out.classify(v, Brep_dimension::edge, best);
    }
  };
  for(auto v : mesh.vertices())
    if(corner_of(v) >= 0)
      for(auto h : outgoing[std::size_t(v)])
        if(!visited[std::size_t(mesh.edge(h))])
          trace(h);
  for(auto e : mesh.edges())
    if(is_feature(e) && !visited[std::size_t(e)])
      trace(mesh.halfedge(e));
  for(std::size_t i = 0; i < brep.number_of_edges(); ++i)
    if(chains_of_edge[i] != 1)
      throw Meshing_error("surface meshing: B-rep edge " + std::to_string(i) + " (between surfaces '" +
                          brep.surface(std::size_t((std::max)(0, brep.edge(i).surfaces[0]))).name + "' and '" +
                          brep.surface(std::size_t((std::max)(0, brep.edge(i).surfaces[1]))).name + "') became " +
                          std::to_string(chains_of_edge[i]) + " chains of mesh edges instead of one");
}

/// Moves every vertex onto the B-rep entity it is classified on (closest
/// point on the reference surface or edge polyline; corners exactly).
template <class K>
void project_on_brep(const Brep<K>& brep, Classified_surface_mesh<K>& out)
{
  auto& mesh = out.mesh();
  for(auto v : mesh.vertices()) {
    const int entity = out.entity(v);
    switch(out.brep_dimension(v)) {
    case Brep_dimension::vertex: mesh.point(v) = brep.vertex(std::size_t(entity)).point; break;
    case Brep_dimension::edge: mesh.point(v) = brep.closest_point_on_edge(std::size_t(entity), mesh.point(v)); break;
    default: mesh.point(v) = brep.closest_point_on_surface(std::size_t(entity), mesh.point(v)); break;
    }
  }
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_TRACE_BREP_EDGES_H
