// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The volume cross-check: the sum of the cell volumes against the volume the
// boundary faces enclose (divergence theorem). It is a floating-point
// cross-check of the bookkeeping, not a decision of validity; see
// check_mesh.h for why the exact checks already imply the equality.
//
// Both sides are sums of signed tetrahedra over triangulated faces. A
// quadrilateral is cut along the diagonal through its smallest vertex
// index, a rule that depends on the face alone, so the two cells sharing it,
// or the cell and the boundary face on it, cut it alike and the interior
// faces cancel exactly in exact arithmetic. A boundary face is taken in the
// orientation of the cell face it lies on (an inward face is a warning,
// not a defect); a boundary face on no cell is taken as it is.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_ENCLOSED_VOLUME_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_ENCLOSED_VOLUME_H

#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Face_conformity.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <array>
#include <cmath>
#include <sstream>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Relative tolerance of the cross-check, on the scale of the summed terms:
/// rounding errors are a few units of 1e-16 per term, so 1e-9 leaves a wide
/// margin while any missing or extra face shows up at once.
constexpr double volume_cross_check_tolerance = 1e-9;

struct Signed_volume_sum
{
  double volume = 0;    // sum of the signed terms
  double magnitude = 0; // sum of their absolute values: the scale of the rounding error

  // 6 x the signed volume of the tetrahedron (origin, a, b, c), relative to `origin`.
  template <class Point>
  void add_triangle(const Point& origin, const Point& a, const Point& b, const Point& c)
  {
    const double ax = CGAL::to_double(a.x()) - CGAL::to_double(origin.x());
    const double ay = CGAL::to_double(a.y()) - CGAL::to_double(origin.y());
    const double az = CGAL::to_double(a.z()) - CGAL::to_double(origin.z());
    const double bx = CGAL::to_double(b.x()) - CGAL::to_double(origin.x());
    const double by = CGAL::to_double(b.y()) - CGAL::to_double(origin.y());
    const double bz = CGAL::to_double(b.z()) - CGAL::to_double(origin.z());
    const double cx = CGAL::to_double(c.x()) - CGAL::to_double(origin.x());
    const double cy = CGAL::to_double(c.y()) - CGAL::to_double(origin.y());
    const double cz = CGAL::to_double(c.z()) - CGAL::to_double(origin.z());
    const double term = (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6.0;
    volume += term;
    magnitude += std::abs(term);
  }

  // A face of n vertices, a quadrilateral cut along the diagonal through its smallest index.
  template <class Mesh>
  void add_face(const Mesh& mesh, const typename Mesh::Point_3& origin, const std::array<Vertex_index, 4>& v, int n)
  {
    if(n == 3) {
      add_triangle(origin, mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
      return;
    }
    int first = 0;
    for(int k = 1; k < 4; ++k)
      if(v[k] < v[first])
        first = k;
    const auto& p0 = mesh.point(v[first]);
    const auto& p1 = mesh.point(v[(first + 1) % 4]);
    const auto& p2 = mesh.point(v[(first + 2) % 4]);
    const auto& p3 = mesh.point(v[(first + 3) % 4]);
    add_triangle(origin, p0, p1, p2);
    add_triangle(origin, p0, p2, p3);
  }
};

/// Fills `report.cell_volume` and `report.boundary_volume` and reports a
/// mismatch beyond the floating-point tolerance.
template <class Mesh>
void check_enclosed_volume(const Mesh& mesh, const Element_status& status, const Face_adjacency& adjacency,
                           Mesh_check_report& report, Defect_collector& defects)
{
  const Cell_numbering numbering(mesh);

  // Each cell against its own first vertex: accurate, and independent of the origin.
  Signed_volume_sum cells;
  for_each_cell_type([&](auto n) {
    constexpr int N = decltype(n)::value;
    const auto& list = mesh.template cells<N>();
    for(std::size_t i = 0; i < list.size(); ++i) {
      if(!status.cell_measurable(numbering.template id<N>(i)))
        continue;
      Signed_volume_sum cell;
      const auto& origin = mesh.point(list[i].vertices[0]);
      for(int f = 0; f < Cell_faces<N>::number_of_faces; ++f) {
        std::array<Vertex_index, 4> v;
        const int size = cell_face_vertices(list[i], f, v);
        cell.add_face(mesh, origin, v, size);
      }
      cells.volume += cell.volume;
      cells.magnitude += std::abs(cell.volume);
    }
  });

  // The boundary against the centre of its bounding box, to keep the terms small.
  Bbox_3 bbox;
  bool any = false;
  auto grow = [&](const auto& faces, int n) {
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(status.boundary_measurable(n, i))
        for(Vertex_index v : faces[i].vertices) {
          bbox += mesh.point(v).bbox();
          any = true;
        }
  };
  grow(mesh.boundary_triangles(), 3);
  grow(mesh.boundary_quadrilaterals(), 4);
  const typename Mesh::Point_3 origin = any ? typename Mesh::Point_3((bbox.xmin() + bbox.xmax()) / 2,
                                                                     (bbox.ymin() + bbox.ymax()) / 2,
                                                                     (bbox.zmin() + bbox.zmax()) / 2)
                                            : typename Mesh::Point_3(0, 0, 0);
  Signed_volume_sum boundary;
  auto add = [&](const auto& faces, int n) {
    for(std::size_t i = 0; i < faces.size(); ++i) {
      if(!status.boundary_measurable(n, i))
        continue;
      std::array<Vertex_index, 4> v{{no_vertex, no_vertex, no_vertex, no_vertex}};
      for(int k = 0; k < n; ++k)
        v[k] = faces[i].vertices[adjacency.inward[n - 3][i] ? n - 1 - k : k];
      boundary.add_face(mesh, origin, v, n);
    }
  };
  add(mesh.boundary_triangles(), 3);
  add(mesh.boundary_quadrilaterals(), 4);

  report.cell_volume = cells.volume;
  report.boundary_volume = boundary.volume;
  const double difference = std::abs(cells.volume - boundary.volume);
  const double tolerance = volume_cross_check_tolerance * (cells.magnitude + boundary.magnitude);
  if(!(difference <= tolerance))
    defects.add(Defect_kind::volume_mismatch, [&] {
      std::ostringstream out;
      out.precision(12);
      out << "the cells' volumes sum to " << cells.volume << ", the boundary faces enclose " << boundary.volume
          << " (difference " << difference << ", floating-point tolerance " << tolerance << ")";
      return out.str();
    });
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_ENCLOSED_VOLUME_H
