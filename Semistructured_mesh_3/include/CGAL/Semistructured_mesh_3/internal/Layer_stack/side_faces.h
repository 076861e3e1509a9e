// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The side faces of the layer stack: the quadrilaterals of every layer above
// the edges where the viscous region meets a patch that is not inflated (or
// the surface's open rim), in the uniform numbering k * n + i.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_SIDE_FACES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_SIDE_FACES_H

#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>

#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// A side face of a column on a patch that is not inflated (or the open rim),
/// in the uniform numbering `k * number_of_nodes() + i`.
struct Side_face
{
  std::array<Vertex_index, 4> vertices;
  Patch_id patch;
};

/// The side quadrilaterals of every layer of the columns (on the faces
/// flagged in `inflated`, per face of `surface`), oriented out of the layer
/// region, in the uniform numbering (before any collapse). The
/// patch `"layer_rim"` is added to `stack.mesh` at the first open rim edge
/// (`rim_patch`, -1 before).
template <class K>
std::vector<Side_face> side_quadrilaterals(const Classified_surface_mesh<K>& surface, const std::vector<bool>& inflated,
                                           Layer_stack<K>& stack, Patch_id& rim_patch)
{
  const auto& mesh = surface.mesh();
  const std::size_t n = stack.number_of_nodes();
  const auto uniform = [&](typename Classified_surface_mesh<K>::vertex_descriptor v, int k) {
    return Vertex_index(std::size_t(k) * n + std::size_t(stack.node_of_surface_vertex[std::size_t(v)]));
  };
  std::vector<Side_face> sides;
  for(auto f : mesh.faces()) {
    if(!inflated[std::size_t(f)])
      continue;
    for(auto g : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto opposite = mesh.opposite(g);
      Patch_id side_patch;
      if(mesh.is_border(opposite)) {
        if(rim_patch < 0)
          rim_patch = stack.mesh.add_patch("layer_rim");
        side_patch = rim_patch;
      } else {
        side_patch = surface.patch(mesh.face(opposite));
        if(inflated[std::size_t(mesh.face(opposite))])
          continue; // an inner edge of the inflated region: two columns share the faces
      }
      const auto s = mesh.source(g), t = mesh.target(g);
      for(int k = 1; k <= stack.number_of_layers; ++k)
        sides.push_back(Side_face{{{uniform(t, k - 1), uniform(s, k - 1), uniform(s, k), uniform(t, k)}}, side_patch});
    }
  }
  return sides;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_SIDE_FACES_H
