// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality and conformity of a surface mesh on a B-rep: counts, triangle
// angles, distance to the reference geometry, and the topological checks the
// later stages rely on (closed, manifold, free of self-intersections, every
// B-rep edge a chain of mesh edges).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SURFACE_MESH_QUALITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_SURFACE_MESH_QUALITY_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
/// Figures of a surface mesh on a B-rep (see `measure_surface_mesh_quality()`).
struct Surface_mesh_quality
{
  std::size_t patches = 0, edges = 0, corners = 0; ///< of the B-rep
  std::size_t vertices = 0, triangles = 0;
  double min_angle = 180, max_angle = 0; ///< degrees, over all triangle angles
  /// Smallest angle not located at a B-rep vertex (an input corner sharper than
  /// the mesh's angles forces small angles there, and only there).
  double min_angle_away_from_corners = 180;
  /// Largest distance from a mesh vertex to the reference surface, and to the
  /// entity it is classified on (both should be rounding-level).
  double max_vertex_distance = 0, max_vertex_distance_to_entity = 0;
  /// Largest distance to the reference surface of the face centroids and edge
  /// midpoints (the chordal error of the triangulation).
  double max_face_deviation = 0;
  double bbox_diagonal = 0;
  bool closed = false, manifold = false, self_intersecting = true;
  /// B-rep edges found as one chain of mesh edges from their start to their
  /// end vertex (or one loop), between the right surfaces.
  std::size_t preserved_edges = 0;
  /// The others, each named by its two surfaces and its end points.
  std::vector<std::string> broken_edges;
  /// Vertices whose classification does not match the faces around them.
  std::size_t misclassified_vertices = 0;
  std::size_t triangles_per_patch_min = 0;
};

namespace internal {

/// Vertices around which the halfedges form more than one umbrella, in
/// linear time (PMP::is_non_manifold_vertex() scans all halfedges per vertex).
template <class Mesh>
std::size_t number_of_non_manifold_vertices(const Mesh& mesh)
{
  std::vector<std::size_t> incoming(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for(auto h : mesh.halfedges())
    ++incoming[std::size_t(mesh.target(h))];
  std::size_t count = 0;
  for(auto v : mesh.vertices())
    if(incoming[std::size_t(v)] != CGAL::halfedges_around_target(mesh.halfedge(v), mesh).size())
      ++count;
  return count;
}

/// B-rep edge `e` for messages: its number, its two surfaces and its ends.
template <class K>
std::string describe_brep_edge(const Brep<K>& brep, std::size_t e)
{
  const auto& edge = brep.edge(e);
  auto name = [&](Patch_id s) {
    return s >= 0 ? "'" + brep.surface(std::size_t(s)).name + "'" : std::string("(border)");
  };
  return "B-rep edge " + std::to_string(e) + " between " + name(edge.surfaces[0]) + " and " + name(edge.surfaces[1]) +
         " from " + describe_point(edge.points.front()) + " to " + describe_point(edge.points.back());
}

/// Checks that the mesh vertices on B-rep edge `e`, in the order of their
/// arc length along it, are joined one to the next (and the first and last to
/// its end vertices, or to each other around a loop) by mesh edges with the
/// edge's two surfaces on their sides. Other mesh edges between vertices of
/// the edge are chords across a face (across a thin wedge, say) and do not
/// count for or against it.
template <class K>
bool edge_is_one_chain(const Brep<K>& brep, const Classified_surface_mesh<K>& out, std::size_t e)
{
  using vertex_descriptor = typename Classified_surface_mesh<K>::vertex_descriptor;
  const auto& mesh = out.mesh();
  const auto& edge = brep.edge(e);
  const double length = edge.length;
  std::vector<std::pair<double, vertex_descriptor>> chain;
  vertex_descriptor start = mesh.null_vertex(), end = mesh.null_vertex();
  for(auto v : mesh.vertices()) {
    const int d = out.dimension(v), i = out.entity(v);
    if(d == 1 && i == int(e))
      chain.emplace_back(brep.arc_length_on_edge(e, mesh.point(v)), v);
    else if(d == 0 && i == edge.start_vertex)
      start = v;
    if(d == 0 && i == edge.end_vertex)
      end = v;
  }
  std::sort(chain.begin(), chain.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if(edge.start_vertex >= 0) {
    if(start == mesh.null_vertex() || end == mesh.null_vertex())
      return false;
    chain.insert(chain.begin(), {0., start});
    chain.emplace_back(length, end);
  } else if(chain.size() < 3)
    return false; // a loop of fewer than three mesh edges
  else
    chain.push_back(chain.front()); // around the loop
  if(chain.size() < 2 || (chain.size() == 2 && start == end))
    return false;
  const std::multiset<Patch_id> wanted{edge.surfaces[0], edge.surfaces[1]};
  for(std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const auto found = CGAL::halfedge(chain[k].second, chain[k + 1].second, mesh);
    if(!found.second)
      return false;
    const auto h = found.first, o = mesh.opposite(h);
    const std::multiset<Patch_id> sides{mesh.is_border(h) ? -1 : out.patch(mesh.face(h)),
                                        mesh.is_border(o) ? -1 : out.patch(mesh.face(o))};
    if(sides != wanted)
      return false;
  }
  return true;
}

} // namespace internal

/// \ingroup PkgSemistructuredMesh3Brep
/// Measures `out` against the B-rep it was made on. Angles and distances are
/// computed in doubles; self-intersection is the exact PMP test.
template <class K>
Surface_mesh_quality measure_surface_mesh_quality(const Classified_surface_mesh<K>& out, const Brep<K>& brep)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Surface_mesh_quality q;
  const auto& mesh = out.mesh();
  q.patches = brep.number_of_surfaces();
  q.edges = brep.number_of_edges();
  q.corners = brep.number_of_vertices();
  q.vertices = mesh.number_of_vertices();
  q.triangles = mesh.number_of_faces();
  q.bbox_diagonal = brep.bbox_diagonal();
  std::vector<std::size_t> per_patch(brep.number_of_surfaces(), 0);
  auto distance = [](const auto& a, const auto& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); };
  for(auto f : mesh.faces()) {
    if(out.patch(f) >= 0 && std::size_t(out.patch(f)) < per_patch.size())
      ++per_patch[std::size_t(out.patch(f))];
    const auto h = mesh.halfedge(f);
    const std::array<typename Classified_surface_mesh<K>::vertex_descriptor, 3> v{
      {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))}};
    for(int k = 0; k < 3; ++k) {
      const auto& p = mesh.point(v[k]);
      const auto a = mesh.point(v[(k + 1) % 3]) - p, b = mesh.point(v[(k + 2) % 3]) - p;
      const double angle = CGAL::to_double(CGAL::approximate_angle(a, b));
      q.min_angle = (std::min)(q.min_angle, angle);
      q.max_angle = (std::max)(q.max_angle, angle);
      if(out.dimension(v[k]) != 0)
        q.min_angle_away_from_corners = (std::min)(q.min_angle_away_from_corners, angle);
      const auto midpoint = CGAL::midpoint(p, mesh.point(v[(k + 1) % 3]));
      q.max_face_deviation = (std::max)(q.max_face_deviation, std::sqrt(CGAL::to_double(brep.squared_distance_to_reference(midpoint))));
    }
    const auto c = CGAL::centroid(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
    q.max_face_deviation = (std::max)(q.max_face_deviation, std::sqrt(CGAL::to_double(brep.squared_distance_to_reference(c))));
  }
  q.triangles_per_patch_min = per_patch.empty() ? 0 : *std::min_element(per_patch.begin(), per_patch.end());
  for(auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    q.max_vertex_distance = (std::max)(q.max_vertex_distance, std::sqrt(CGAL::to_double(brep.squared_distance_to_reference(p))));
    const int entity = out.entity(v);
    double d = std::numeric_limits<double>::infinity();
    bool consistent = entity >= 0;
    if(consistent) {
      switch(out.brep_dimension(v)) {
      case Brep_dimension::vertex:
        consistent = std::size_t(entity) < brep.number_of_vertices();
        if(consistent)
          d = distance(brep.vertex(std::size_t(entity)).point, p);
        break;
      case Brep_dimension::edge:
        consistent = std::size_t(entity) < brep.number_of_edges();
        if(consistent)
          d = distance(brep.closest_point_on_edge(std::size_t(entity), p), p);
        break;
      default:
        consistent = std::size_t(entity) < brep.number_of_surfaces();
        if(consistent) {
          d = distance(brep.closest_point_on_surface(std::size_t(entity), p), p);
          for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) // all faces on that surface
            if(f != mesh.null_face() && out.patch(f) != entity)
              consistent = false;
        }
      }
    }
    if(!consistent)
      ++q.misclassified_vertices;
    q.max_vertex_distance_to_entity = (std::max)(q.max_vertex_distance_to_entity, d);
  }
  q.closed = CGAL::is_closed(mesh);
  q.manifold = internal::number_of_non_manifold_vertices(mesh) == 0;
  q.self_intersecting = PMP::does_self_intersect<Semistructured_mesh_3::internal::Parallel_if_safe_tag<K>>(mesh);
  for(std::size_t e = 0; e < brep.number_of_edges(); ++e) {
    if(internal::edge_is_one_chain(brep, out, e)) {
      ++q.preserved_edges;
      continue;
    }
    q.broken_edges.push_back(internal::describe_brep_edge(brep, e));
  }
  return q;
}

/// \ingroup PkgSemistructuredMesh3Brep
/// Prints `q` as a table for people.
inline void print_surface_mesh_quality(std::ostream& os, const Surface_mesh_quality& q)
{
  const auto flags = os.flags();
  os << std::left;
  auto row = [&](const char* name, const auto& value) { os << "  " << std::setw(32) << name << value << "\n"; };
  row("patches / edges / corners", std::to_string(q.patches) + " / " + std::to_string(q.edges) + " / " +
                                     std::to_string(q.corners));
  row("vertices", q.vertices);
  row("triangles", q.triangles);
  os << std::fixed << std::setprecision(2);
  row("min angle (deg)", q.min_angle);
  row("min angle off corners (deg)", q.min_angle_away_from_corners);
  row("max angle (deg)", q.max_angle);
  os << std::scientific << std::setprecision(3);
  row("max vertex distance / bbox", q.max_vertex_distance / q.bbox_diagonal);
  row("max face deviation / bbox", q.max_face_deviation / q.bbox_diagonal);
  row("closed / manifold", std::string(q.closed ? "yes" : "NO") + " / " + (q.manifold ? "yes" : "NO"));
  row("self-intersections", q.self_intersecting ? "YES" : "none");
  row("B-rep edges kept as chains", std::to_string(q.preserved_edges) + " of " + std::to_string(q.edges));
  for(const std::string& e : q.broken_edges)
    os << "    not a chain: " << e << "\n";
  os.flags(flags);
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SURFACE_MESH_QUALITY_H
