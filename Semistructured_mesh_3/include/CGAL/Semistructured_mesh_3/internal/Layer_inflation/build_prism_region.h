// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cells of the layer stack and the closed boundary of their region:
// wall triangles, top triangles, and the side faces on the patches the
// layers slide on (or on the open rim). Where the nodes of a column have
// different numbers of layers, the column collapses above the lowest one
// (Prism_checks/collapse_columns.h): the clamp is a function of the node
// alone, so neighbouring columns agree on every shared face.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_BUILD_PRISM_REGION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_BUILD_PRISM_REGION_H

#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/side_faces.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

/// Adds the cells and boundary faces to `stack.mesh`, whose points are
/// already placed (`stack.vertex()` and `stack.node_layers` set); `inflated`
/// flags the faces that carry a column (per face of `surface`). The cells of a column follow each other from the
/// wall up, the columns in face order.
template <class K>
void build_prism_region(const Classified_surface_mesh<K>& surface, const std::vector<bool>& inflated,
                        Layer_stack<K>& stack)
{
  const auto& mesh = surface.mesh();
  auto& out = stack.mesh;
  const int layers = stack.number_of_layers;
  const std::size_t n = stack.number_of_nodes();
  for(const std::string& name : surface.patch_names())
    out.patch_names().push_back(name); // the same ids as the surface mesh, duplicates kept
  stack.top_patch = out.add_patch("layer_top");
  Patch_id rim_patch = -1;
  const auto node = [&](typename Classified_surface_mesh<K>::vertex_descriptor v) {
    return std::size_t(stack.node_of_surface_vertex[std::size_t(v)]);
  };
  // the collapse works in the uniform numbering k * n + i; `at` maps it to the mesh's vertices
  const Stack_numbering numbering{n, &stack.node_layers};
  const auto at = [&](Vertex_index uniform) {
    return stack.vertex(std::size_t(uniform) % n, int(std::size_t(uniform) / n));
  };
  for(auto f : mesh.faces()) {
    if(!inflated[std::size_t(f)])
      continue;
    const auto h = mesh.halfedge(f);
    // the face (a, b, c) is oriented out of the domain: the prism bottom is (a, c, b)
    const std::size_t a = node(mesh.source(h)), b = node(mesh.target(h)), c = node(mesh.target(mesh.next(h)));
    const Column column{{{a, c, b}}};
    for(int k = 1; k <= layers; ++k) {
      const Layer_cell cell =
        collapsed_cell(column, std::uint32_t(stack.surface_face_of_column.size()), k, numbering);
      const auto& v = cell.vertices;
      if(cell.size == 6)
        out.add_prism({at(v[0]), at(v[1]), at(v[2]), at(v[3]), at(v[4]), at(v[5])}, Cell_region::boundary_layer, k);
      else if(cell.size == 5)
        out.add_pyramid(at(v[0]), at(v[1]), at(v[2]), at(v[3]), at(v[4]), Cell_region::boundary_layer, k);
      else if(cell.size == 4)
        out.add_tetrahedron(at(v[0]), at(v[1]), at(v[2]), at(v[3]), Cell_region::boundary_layer, k);
    }
    stack.surface_face_of_column.push_back(std::size_t(f));
    out.add_boundary_triangle(stack.vertex(a, 0), stack.vertex(b, 0), stack.vertex(c, 0), surface.patch(f));
    const std::array<Vertex_index, 3> top{{stack.vertex(a, layers), stack.vertex(c, layers), stack.vertex(b, layers)}};
    out.add_boundary_triangle(top[0], top[1], top[2], stack.top_patch);
    stack.top_triangles.push_back(top);
  }
  for(const Side_face& side : side_quadrilaterals(surface, inflated, stack, rim_patch)) {
    // clamped like the cells: a quadrilateral, a triangle (one node above its top) or nothing
    std::array<Vertex_index, 4> q;
    for(std::size_t j = 0; j < 4; ++j)
      q[j] = at(side.vertices[j]);
    const bool s_up = q[1] != q[2], t_up = q[0] != q[3];
    if(s_up && t_up)
      out.add_boundary_quadrilateral(q[0], q[1], q[2], q[3], side.patch);
    else if(s_up)
      out.add_boundary_triangle(q[0], q[1], q[2], side.patch);
    else if(t_up)
      out.add_boundary_triangle(q[0], q[1], q[3], side.patch);
  }
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_BUILD_PRISM_REGION_H
