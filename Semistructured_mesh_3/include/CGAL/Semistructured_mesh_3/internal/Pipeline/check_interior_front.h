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
#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>

#include <algorithm>
#include <array>
#include <map>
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
  using Edge = std::pair<Vertex_index, Vertex_index>;
  std::map<Edge, std::vector<std::size_t>> uses; // directed edge -> triangles
  for(std::size_t t = 0; t < front.size(); ++t)
    for(int i = 0; i < 3; ++i)
      uses[{front[t][std::size_t(i)], front[t][std::size_t((i + 1) % 3)]}].push_back(t);
  const auto where = [&](Vertex_index a, Vertex_index b) {
    return "edge " + std::to_string(a) + "-" + std::to_string(b) + " from " + describe_point(mesh.point(a)) +
           " to " + describe_point(mesh.point(b));
  };
  for(const auto& entry : uses) {
    const Edge& e = entry.first;
    const auto reverse = uses.find({e.second, e.first});
    const std::size_t opposite = reverse == uses.end() ? 0 : reverse->second.size();
    if(entry.second.size() != 1 || opposite != 1) {
      std::string message = "the interior front is not closed and manifold at its " + where(e.first, e.second) +
                            ": used " + std::to_string(entry.second.size()) + " time(s) in this direction (by the " +
                            what(entry.second.front()) + ") and " + std::to_string(opposite) +
                            " time(s) in the other";
      throw Meshing_error(message);
    }
  }
  // one fan per vertex: walk around each vertex through the triangles that share an edge
  std::map<Vertex_index, std::vector<std::size_t>> around;
  for(std::size_t t = 0; t < front.size(); ++t)
    for(Vertex_index v : front[t])
      around[v].push_back(t);
  for(const auto& entry : around) {
    const Vertex_index v = entry.first;
    // next triangle around v: the one using, in the other direction, the edge (v, w) where w follows v
    std::size_t visited = 0, t = entry.second.front();
    do {
      const auto& tri = front[t];
      const std::size_t i = std::size_t(std::find(tri.begin(), tri.end(), v) - tri.begin());
      const Vertex_index before = tri[(i + 2) % 3];
      t = uses.at({v, before}).front();
      ++visited;
    } while(t != entry.second.front() && visited <= entry.second.size());
    if(visited != entry.second.size())
      throw Meshing_error("the interior front is pinched at vertex " + std::to_string(v) + " " +
                          describe_point(mesh.point(v)) + ": its triangles form more than one fan");
  }
}

} // namespace Pipeline
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_CHECK_INTERIOR_FRONT_H
