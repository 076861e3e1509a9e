// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A layer stack whose nodes have different numbers of layers keeps only the
// vertices its cells use (so that check_mesh() accepts it). The prism checks
// work in the uniform numbering k * n + i, every node with a vertex at every
// layer; this gives the stack that numbering back: its top vertex repeated
// above each node's layers (vertices no cell uses), and the side faces as
// the full quadrilaterals of every layer, which the checks clamp again.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_UNIFORM_NUMBERING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_UNIFORM_NUMBERING_H

#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/side_faces.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Renumbers `stack.mesh` to `k * number_of_nodes() + i` (nothing to do if
/// it already is). Its boundary triangles on the side patches are dropped
/// and the side faces become the quadrilaterals of every layer; the wall
/// and top triangles, `top_triangles` and the cells keep their vertices.
/// `stack.vertex()` is then the uniform numbering.
template <class K>
void to_uniform_numbering(Layer_stack<K>& stack, const Classified_surface_mesh<K>& surface)
{
  if(stack.vertex_of_node_layer.empty())
    return;
  const std::size_t n = stack.number_of_nodes();
  const int top = stack.number_of_layers;
  auto& mesh = stack.mesh;
  if(stack.vertex_of_node_layer.size() != n * std::size_t(top + 1) || stack.node_layers.size() != n)
    throw Input_error("remove_invalid_prisms: the layer stack is not as inflate_layers() made it: its vertex "
                      "numbering does not match its nodes and layers");
  std::vector<typename K::Point_3> points(n * std::size_t(top + 1));
  std::vector<std::int64_t> uniform(mesh.number_of_vertices(), -1);
  for(int k = 0; k <= top; ++k)
    for(std::size_t i = 0; i < n; ++i) {
      const Vertex_index v = stack.vertex(i, k);
      if(std::size_t(v) >= mesh.number_of_vertices())
        throw Input_error("remove_invalid_prisms: the layer stack is not as inflate_layers() made it: a vertex "
                          "of its numbering is not in its mesh");
      points[std::size_t(k) * n + i] = mesh.point(v);
      if(k <= stack.node_layers[i])
        uniform[std::size_t(v)] = std::int64_t(std::size_t(k) * n + i);
    }
  const auto renumber = [&](Vertex_index& v) {
    if(std::size_t(v) >= uniform.size() || uniform[std::size_t(v)] < 0)
      throw Input_error("remove_invalid_prisms: the layer stack is not as inflate_layers() made it: a face or "
                        "cell uses a vertex that is no node at a layer");
    v = Vertex_index(std::size_t(uniform[std::size_t(v)]));
  };
  for(auto& c : mesh.prisms())
    for(auto& v : c.vertices)
      renumber(v);
  for(auto& c : mesh.pyramids())
    for(auto& v : c.vertices)
      renumber(v);
  for(auto& c : mesh.tetrahedra())
    for(auto& v : c.vertices)
      renumber(v);
  for(auto& t : stack.top_triangles)
    for(auto& v : t)
      renumber(v);
  std::vector<bool> inflated(surface.mesh().number_of_faces(), false);
  for(std::size_t f : stack.surface_face_of_column)
    inflated[f] = true;
  auto& triangles = mesh.boundary_triangles();
  std::vector<typename Hybrid_mesh_3<K>::Boundary_triangle> kept;
  // the tops and the wall faces (the first vertices are the wall's), not the clamped side triangles
  const auto on_wall = [&](Vertex_index v) { return std::size_t(v) < n; };
  for(auto t : triangles)
    if(t.patch == stack.top_patch || (on_wall(t.vertices[0]) && on_wall(t.vertices[1]) && on_wall(t.vertices[2]))) {
      for(auto& v : t.vertices)
        renumber(v);
      kept.push_back(t);
    }
  triangles = std::move(kept);
  mesh.boundary_quadrilaterals().clear();
  Patch_id rim_patch = mesh.find_patch("layer_rim");
  stack.vertex_of_node_layer.clear();
  mesh.points() = std::move(points);
  for(const Side_face& side : side_quadrilaterals(surface, inflated, stack, rim_patch))
    mesh.add_boundary_quadrilateral(side.vertices[0], side.vertices[1], side.vertices[2], side.vertices[3], side.patch);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_UNIFORM_NUMBERING_H
