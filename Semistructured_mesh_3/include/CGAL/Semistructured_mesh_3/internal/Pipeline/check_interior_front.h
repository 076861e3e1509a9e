// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The interior front (prism tops, exposed faces, triangles of the patches that
// are not inflated) must be closed and manifold before the fill: the pipeline
// made it, so a defect is a meshing error, named here with its place.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_INTERIOR_FRONT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_INTERIOR_FRONT_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Soup_topology.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Pipeline {

/// Throws `Meshing_error` unless every edge of `front` is used by exactly two
/// of its triangles, in opposite directions, and the triangles around each
/// vertex form a single fan (no pinched vertex). `what` names the front of
/// each triangle (e.g. `"top of the layers"`, `"patch inlet"`).
template <class GT, class Describe>
void check_interior_front(const Hybrid_mesh_3<GT>& mesh, const std::vector<std::array<Vertex_index, 3>>& front,
                          const Describe& what)
{
  const auto where = [&](Vertex_index a, Vertex_index b) {
    return "edge " + std::to_string(a) + "-" + std::to_string(b) + " from " + describe_point(mesh.point(a)) +
           " to " + describe_point(mesh.point(b));
  };
  const Soup_edge_uses<Vertex_index> edges(front);
  edges.for_each_edge([&](const auto* use, const auto* end) {
    if(end - use == 2 && use[0].forward != use[1].forward)
      return;
    // Named in the direction the first of its triangles runs along it.
    const bool forward = use->forward;
    const std::size_t along = std::size_t(std::count_if(use, end, [&](const auto& u) { return u.forward == forward; }));
    const Vertex_index from = forward ? use->low : use->high, to = forward ? use->high : use->low;
    throw Meshing_error("the interior front is not closed and manifold at its " + where(from, to) + ": used " +
                        std::to_string(along) + " time(s) in this direction (by the " + what(use->face) + ") and " +
                        std::to_string(std::size_t(end - use) - along) + " time(s) in the other");
  });
  const std::vector<Pinched_vertex> pinched = pinched_vertices(front, edges);
  if(!pinched.empty()) {
    const Vertex_index v = Vertex_index(pinched.front().vertex);
    throw Meshing_error("the interior front is pinched at vertex " + std::to_string(v) + " " +
                        describe_point(mesh.point(v)) + ": its triangles form more than one fan");
  }
}

} // namespace Pipeline
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_INTERIOR_FRONT_H
