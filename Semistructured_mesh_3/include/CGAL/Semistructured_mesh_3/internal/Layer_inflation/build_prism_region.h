// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The prisms of the layer stack and the closed boundary of the prism region:
// wall triangles, top triangles, and the side quadrilaterals on the patches
// the layers slide on (or on the open rim).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_BUILD_PRISM_REGION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_BUILD_PRISM_REGION_H

#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

/// Adds the prisms and boundary faces to `stack.mesh`, whose points are
/// already placed; `viscous` flags the patch ids.
template <class K>
void build_prism_region(const Classified_surface_mesh<K>& surface, const std::vector<bool>& viscous,
                        Layer_stack<K>& stack)
{
  const auto& mesh = surface.mesh();
  auto& out = stack.mesh;
  const int layers = stack.number_of_layers;
  for(const std::string& name : surface.patch_names())
    out.patch_names().push_back(name); // the same ids as the surface mesh, duplicates kept
  stack.top_patch = out.add_patch("layer_top");
  Patch_id rim_patch = -1;
  const auto node = [&](typename Classified_surface_mesh<K>::vertex_descriptor v) {
    return std::size_t(stack.node_of_surface_vertex[std::size_t(v)]);
  };
  for(auto f : mesh.faces()) {
    if(!viscous[std::size_t(surface.patch(f))])
      continue;
    const auto h = mesh.halfedge(f);
    // the face (a, b, c) is oriented out of the domain: the prism bottom is (a, c, b)
    const std::size_t a = node(mesh.source(h)), b = node(mesh.target(h)), c = node(mesh.target(mesh.next(h)));
    stack.surface_face_of_column.push_back(std::size_t(f));
    for(int k = 1; k <= layers; ++k)
      out.add_prism({stack.vertex(a, k - 1), stack.vertex(c, k - 1), stack.vertex(b, k - 1), stack.vertex(a, k),
                     stack.vertex(c, k), stack.vertex(b, k)},
                    Cell_region::boundary_layer, k);
    out.add_boundary_triangle(stack.vertex(a, 0), stack.vertex(b, 0), stack.vertex(c, 0), surface.patch(f));
    const std::array<Vertex_index, 3> top{{stack.vertex(a, layers), stack.vertex(c, layers), stack.vertex(b, layers)}};
    out.add_boundary_triangle(top[0], top[1], top[2], stack.top_patch);
    stack.top_triangles.push_back(top);
    for(auto g : CGAL::halfedges_around_face(h, mesh)) {
      const auto opposite = mesh.opposite(g);
      Patch_id side_patch;
      if(mesh.is_border(opposite)) {
        if(rim_patch < 0)
          rim_patch = out.add_patch("layer_rim");
        side_patch = rim_patch;
      } else {
        side_patch = surface.patch(mesh.face(opposite));
        if(viscous[std::size_t(side_patch)])
          continue; // an inner edge of the viscous region: two prism columns share the quads
      }
      const std::size_t s = node(mesh.source(g)), t = node(mesh.target(g));
      for(int k = 1; k <= layers; ++k)
        out.add_boundary_quadrilateral(stack.vertex(t, k - 1), stack.vertex(s, k - 1), stack.vertex(s, k),
                                       stack.vertex(t, k), side_patch);
    }
  }
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_BUILD_PRISM_REGION_H
