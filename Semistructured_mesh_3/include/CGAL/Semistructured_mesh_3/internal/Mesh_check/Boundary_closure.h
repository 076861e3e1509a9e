// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary faces form a closed, tagged surface: every boundary edge is
// used by exactly two boundary faces, and every face names an existing patch.
// Edges are sorted by their end points, so the check is O(n log n).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_CLOSURE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_CLOSURE_H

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
  struct Edge_use
  {
    Vertex_index low, high;
    std::uint32_t face;      // boundary face index
    std::uint8_t size;       // 3 or 4: which boundary face list
    std::uint8_t ascending;  // the face runs from low to high
    bool operator<(const Edge_use& o) const
    {
      return std::tie(low, high, size, face) < std::tie(o.low, o.high, o.size, o.face);
    }
  };
  std::vector<Edge_use> uses;
  uses.reserve(3 * mesh.boundary_triangles().size() + 4 * mesh.boundary_quadrilaterals().size());
  auto collect = [&](const auto& faces, int n) {
    for(std::size_t i = 0; i < faces.size(); ++i) {
      if(!status.boundary_ok(n, i))
        continue;
      for(int k = 0; k < n; ++k) {
        const Vertex_index a = faces[i].vertices[k], b = faces[i].vertices[(k + 1) % n];
        uses.push_back(Edge_use{(std::min)(a, b), (std::max)(a, b), std::uint32_t(i), std::uint8_t(n),
                                std::uint8_t(a < b)});
      }
    }
  };
  collect(mesh.boundary_triangles(), 3);
  collect(mesh.boundary_quadrilaterals(), 4);
  std::sort(uses.begin(), uses.end());

  std::size_t number_inconsistent = 0;
  std::string first_inconsistent;
  for(std::size_t begin = 0, end = 0; begin < uses.size(); begin = end) {
    end = begin + 1;
    while(end < uses.size() && uses[end].low == uses[begin].low && uses[end].high == uses[begin].high)
      ++end;
    const std::size_t count = end - begin;
    if(count == 2) {
      if(uses[begin].ascending == uses[begin + 1].ascending && number_inconsistent++ == 0)
        first_inconsistent = "edge " + std::to_string(uses[begin].low) + "-" + std::to_string(uses[begin].high) +
                             " of " + describe_boundary_face(mesh, uses[begin].size, uses[begin].face) + " and " +
                             describe_boundary_face(mesh, uses[begin + 1].size, uses[begin + 1].face);
      continue;
    }
    defects.add(Defect_kind::open_boundary, [&] {
      std::ostringstream out;
      out << "boundary edge " << uses[begin].low << "-" << uses[begin].high << " is used by " << count
          << (count == 1 ? " boundary face: " : " boundary faces, e.g. ")
          << describe_boundary_face(mesh, uses[begin].size, uses[begin].face) << " (expected 2)";
      return out.str();
    });
  }
  if(number_inconsistent > 0)
    warnings.push_back(std::to_string(number_inconsistent) +
                       " boundary edges are used twice in the same direction (inconsistent orientation), e.g. " +
                       first_inconsistent);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_CLOSURE_H
