// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// snap_to_exact_geometry(): the last step of the surface stage for CAD input:
// every node of the surface mesh moved from the tessellation onto the exact
// CAD surface or curve it lies on, where that keeps every face turned as it
// was and no two faces crossing (exact tests).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SNAP_TO_EXACT_GEOMETRY_H
#define CGAL_SEMISTRUCTURED_MESH_3_SNAP_TO_EXACT_GEOMETRY_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Exact_geometry_report.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
///
/// Moves every node of `surface` (a mesh of `brep` from `mesh_surface()`)
/// that lies inside a B-rep surface or on a B-rep edge onto the exact surface
/// or curve behind it (`Brep::exact_geometry()`, which `IO::read_cad()`
/// provides); B-rep vertices are CAD vertices already. A node whose move
/// would turn one of its faces over or flat (`CGAL::orientation` of the
/// moved face against its normal before the move) stays where it was, and if
/// the moved mesh has crossing faces (`PMP::does_self_intersect`, exact)
/// every node goes back: the result is always as valid as the input. Does
/// nothing when `brep` has no exact geometry.
///
/// The projections run in one thread, so the result does not depend on the
/// number of threads.
template <class K>
Exact_geometry_report snap_to_exact_geometry(const Brep<K>& brep, Classified_surface_mesh<K>& surface)
{
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  Exact_geometry_report report;
  if(!brep.exact_geometry())
    return report;
  report.applied = true;
  report.geometry = brep.exact_geometry()->description();
  auto& mesh = surface.mesh();
  using vertex_descriptor = typename Classified_surface_mesh<K>::vertex_descriptor;
  using face_descriptor = typename Classified_surface_mesh<K>::face_descriptor;

  const auto project = [&](vertex_descriptor v, const Point_3& p) -> std::optional<Point_3> {
    const int entity = surface.entity(v);
    if(entity < 0)
      return std::nullopt;
    switch(surface.brep_dimension(v)) {
    case Brep_dimension::surface: return brep.exact_point_on_surface(std::size_t(entity), p);
    case Brep_dimension::edge: return brep.exact_point_on_edge(std::size_t(entity), p);
    default: return std::nullopt;
    }
  };

  std::vector<Point_3> before(mesh.number_of_vertices());
  std::vector<bool> moved(mesh.number_of_vertices(), false);
  for(vertex_descriptor v : mesh.vertices()) {
    before[std::size_t(v)] = mesh.point(v);
    if(surface.brep_dimension(v) == Brep_dimension::vertex)
      continue;
    const auto q = project(v, mesh.point(v));
    if(!q) {
      ++report.nodes_kept;
      continue;
    }
    mesh.point(v) = *q;
    moved[std::size_t(v)] = true;
  }

  // A face turned over or flat by the moves puts its moved corners back;
  // a corner put back can turn a neighbour, hence the rounds.
  const auto turned = [&](face_descriptor f) {
    std::array<vertex_descriptor, 3> c;
    std::size_t k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      c[k++] = v;
    const Point_3 &a0 = before[std::size_t(c[0])], &b0 = before[std::size_t(c[1])], &c0 = before[std::size_t(c[2])];
    const Vector_3 normal = CGAL::cross_product(b0 - a0, c0 - a0);
    const Point_3 &a = mesh.point(c[0]), &b = mesh.point(c[1]), &cc = mesh.point(c[2]);
    return CGAL::orientation(a, b, cc, a + normal) != CGAL::POSITIVE;
  };
  for(int round = 0; round < 8; ++round) {
    std::vector<vertex_descriptor> back;
    for(face_descriptor f : mesh.faces()) {
      bool any = false;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        any = any || moved[std::size_t(v)];
      if(any && turned(f))
        for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          if(moved[std::size_t(v)])
            back.push_back(v);
    }
    if(back.empty())
      break;
    for(vertex_descriptor v : back)
      if(moved[std::size_t(v)]) {
        mesh.point(v) = before[std::size_t(v)];
        moved[std::size_t(v)] = false;
        ++report.nodes_kept;
      }
  }
  if(CGAL::Polygon_mesh_processing::does_self_intersect<internal::Parallel_if_safe_tag<K>>(mesh)) {
    for(vertex_descriptor v : mesh.vertices())
      if(moved[std::size_t(v)]) {
        mesh.point(v) = before[std::size_t(v)];
        moved[std::size_t(v)] = false;
        ++report.nodes_kept;
      }
  }

  double sum = 0;
  for(vertex_descriptor v : mesh.vertices()) {
    if(!moved[std::size_t(v)])
      continue;
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(before[std::size_t(v)], mesh.point(v))));
    report.max_distance_before = (std::max)(report.max_distance_before, d);
    sum += d;
    (surface.brep_dimension(v) == Brep_dimension::edge ? report.nodes_on_curves : report.nodes_on_surfaces) += 1;
    if(const auto again = project(v, mesh.point(v)))
      report.max_distance_after = (std::max)(
        report.max_distance_after, std::sqrt(CGAL::to_double(CGAL::squared_distance(*again, mesh.point(v)))));
  }
  const std::size_t n = report.nodes_on_surfaces + report.nodes_on_curves;
  report.mean_distance_before = n > 0 ? sum / double(n) : 0;
  return report;
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SNAP_TO_EXACT_GEOMETRY_H
