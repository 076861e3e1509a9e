// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary surface must not intersect itself. Boundary faces that share
// vertices touch there legally; anything more is a crossing (see
// Geometry/Simplex_contact.h). Candidate pairs come from box_self_intersection_d.
//
// A quadrilateral is tested as its two triangles cut along the fixed diagonal
// 0-2. The two halves share that diagonal, so they are tested against each
// other like two adjacent faces: a folded (bow-tie) quadrilateral is caught.
// For a non-planar quadrilateral this is one of its two possible surfaces;
// a face passing between the two would go unnoticed.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_SELF_INTERSECTION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_SELF_INTERSECTION_H

#include <CGAL/box_intersection_d.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Boundary_face_parts.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Simplex_contact.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <mutex>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class Mesh>
void check_boundary_self_intersection(const Mesh& mesh, const Element_status& status, Defect_collector& defects)
{
  using GT = typename Mesh::Geom_traits;
  using Point = typename GT::Point_3;
  using Contact = Simplex_contact<GT>;
  const GT gt;

  const std::vector<Boundary_face_part> parts = boundary_face_parts(mesh, status, gt);

  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
  std::vector<Box> boxes;
  boxes.reserve(parts.size());
  for(std::size_t i = 0; i < parts.size(); ++i) {
    const auto& v = parts[i].vertices;
    boxes.push_back(Box(mesh.point(v[0]).bbox() + mesh.point(v[1]).bbox() + mesh.point(v[2]).bbox(),
                        std::uint32_t(i)));
  }

  // Crossing pairs of boundary faces (size, index), each listed once. The pairs are found on all cores
  // where TBB is (each verdict is the pair's own); sorted below, so the report does not depend on the threads.
  std::vector<std::tuple<int, std::uint32_t, int, std::uint32_t>> crossings;
  std::mutex crossings_mutex; // a crossing is a defect: rare
  const auto test = [&](const Box& a, const Box& b) {
    const auto& pa = parts[a.info()];
    const auto& pb = parts[b.info()];
    const std::array<Point, 3> points_a{
      {mesh.point(pa.vertices[0]), mesh.point(pa.vertices[1]), mesh.point(pa.vertices[2])}};
    const std::array<Point, 3> points_b{
      {mesh.point(pb.vertices[0]), mesh.point(pb.vertices[1]), mesh.point(pb.vertices[2])}};
    if(Contact::meet_properly(Contact::simplex(pa.vertices, points_a), Contact::simplex(pb.vertices, points_b)))
      return;
    auto first = std::make_pair(int(pa.size), pa.face), second = std::make_pair(int(pb.size), pb.face);
    if(second < first)
      std::swap(first, second);
    const std::lock_guard<std::mutex> lock(crossings_mutex);
    crossings.emplace_back(first.first, first.second, second.first, second.second);
  };
  CGAL::box_self_intersection_d<Parallel_if_safe_tag<GT>>(boxes.begin(), boxes.end(), test);
  std::sort(crossings.begin(), crossings.end());
  crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
  for(const auto& [size_a, face_a, size_b, face_b] : crossings)
    defects.add(Defect_kind::boundary_self_intersection, [&, size_a = size_a, face_a = face_a, size_b = size_b,
                                                          face_b = face_b] {
      if(size_a == size_b && face_a == face_b)
        return describe_boundary_face(mesh, size_a, face_a) + " is folded: its two halves overlap";
      return describe_boundary_face(mesh, size_a, face_a) + " and " + describe_boundary_face(mesh, size_b, face_b) +
             " intersect other than in their shared vertices";
    });
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_BOUNDARY_SELF_INTERSECTION_H
