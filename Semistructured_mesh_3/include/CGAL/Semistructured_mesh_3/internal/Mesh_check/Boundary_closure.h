// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary faces form a closed, tagged surface: every boundary edge is
// used by exactly two boundary faces, and every face names an existing patch.
// Edges are sorted by their end points (Geometry/Soup_topology.h), so the
// check is O(n log n).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_CLOSURE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_CLOSURE_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Soup_topology.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Every boundary face must carry the id of one of the mesh's patches.
template <class Mesh>
void check_patch_ids(const Mesh& mesh, const Element_status& status, Defect_collector& defects)
{
  const std::size_t number_of_patches = mesh.number_of_patches();
  auto check = [&](const auto& faces, int n) {
    for(std::size_t i = 0; i < faces.size(); ++i) {
      if(!status.boundary_ok(n, i))
        continue;
      const Patch_id patch = faces[i].patch;
      if(patch >= 0 && std::size_t(patch) < number_of_patches)
        continue;
      defects.add(Defect_kind::untagged_boundary_face, [&] {
        return describe_boundary_face(mesh, n, i) + " has patch id " + std::to_string(patch) + ", but the mesh has " +
               std::to_string(number_of_patches) + " patches";
      });
    }
  };
  check(mesh.boundary_triangles(), 3);
  check(mesh.boundary_quadrilaterals(), 4);
}

/// Every edge of a boundary face must be used by exactly two boundary faces.
/// Two faces using the edge in the same direction are oriented inconsistently:
/// a warning, like an inward face.
template <class Mesh>
void check_boundary_closure(const Mesh& mesh, const Element_status& status, Defect_collector& defects,
                            std::vector<std::string>& warnings)
{
  // One face key for both lists: triangles first, then quadrilaterals.
  const std::size_t number_of_triangles = mesh.boundary_triangles().size();
  const auto size_of = [&](std::size_t key) { return key < number_of_triangles ? 3 : 4; };
  const auto index_of = [&](std::size_t key) {
    return key < number_of_triangles ? key : key - number_of_triangles;
  };
  Soup_edge_uses<Vertex_index> edges;
  edges.reserve(3 * number_of_triangles + 4 * mesh.boundary_quadrilaterals().size());
  auto collect = [&](const auto& faces, int n, std::size_t first_key) {
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(status.boundary_ok(n, i))
        edges.add(faces[i].vertices, first_key + i);
  };
  collect(mesh.boundary_triangles(), 3, 0);
  collect(mesh.boundary_quadrilaterals(), 4, number_of_triangles);
  edges.sort();

  std::size_t number_inconsistent = 0;
  std::string first_inconsistent;
  edges.for_each_edge([&](const auto* use, const auto* end) {
    const std::size_t count = std::size_t(end - use);
    const auto face = [&](std::size_t k) { return describe_boundary_face(mesh, size_of(use[k].face), index_of(use[k].face)); };
    if(count == 2) {
      if(use[0].forward == use[1].forward && number_inconsistent++ == 0)
        first_inconsistent =
          "edge " + std::to_string(use->low) + "-" + std::to_string(use->high) + " of " + face(0) + " and " + face(1);
      return;
    }
    defects.add(Defect_kind::open_boundary, [&] {
      std::ostringstream out;
      out << "boundary edge " << use->low << "-" << use->high << " is used by " << count
          << (count == 1 ? " boundary face: " : " boundary faces, e.g. ") << face(0) << " (expected 2)";
      return out.str();
    });
  });
  if(number_inconsistent > 0)
    warnings.push_back(std::to_string(number_inconsistent) +
                       " boundary edges are used twice in the same direction (inconsistent orientation), e.g. " +
                       first_inconsistent);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_CLOSURE_H
