// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary faces of a mesh as triangles, for the exact triangle
// predicates of the checks: a boundary triangle as it is, a quadrilateral as
// its two halves on the diagonal 0-2 (the one split the checks judge it by).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_FACE_PARTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_FACE_PARTS_H

#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

struct Boundary_face_part
{
  std::array<Vertex_index, 3> vertices;
  std::uint32_t face; // boundary face index in its list
  std::uint8_t size;  // 3: a boundary triangle, 4: half of a boundary quadrilateral
};

/// The triangle parts of the measurable boundary faces, triangles first, in
/// face order. A flat part belongs to a flat cell or to no cell: already a
/// defect, and no argument for the exact triangle predicates; it is left out.
template <class Mesh, class GT>
std::vector<Boundary_face_part> boundary_face_parts(const Mesh& mesh, const Element_status& status, const GT& gt)
{
  std::vector<Boundary_face_part> parts;
  parts.reserve(mesh.boundary_triangles().size() + 2 * mesh.boundary_quadrilaterals().size());
  const auto collinear = gt.collinear_3_object();
  const auto add = [&](const std::array<Vertex_index, 3>& v, std::size_t face, int size) {
    if(!collinear(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])))
      parts.push_back(Boundary_face_part{v, std::uint32_t(face), std::uint8_t(size)});
  };
  for(std::size_t i = 0; i < mesh.boundary_triangles().size(); ++i)
    if(status.boundary_measurable(3, i))
      add(mesh.boundary_triangles()[i].vertices, i, 3);
  for(std::size_t i = 0; i < mesh.boundary_quadrilaterals().size(); ++i)
    if(status.boundary_measurable(4, i)) {
      const auto& q = mesh.boundary_quadrilaterals()[i].vertices;
      add({{q[0], q[1], q[2]}}, i, 4);
      add({{q[0], q[2], q[3]}}, i, 4);
    }
  return parts;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_FACE_PARTS_H
