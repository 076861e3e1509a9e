// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The construction of a Brep from its reference mesh, one named step each:
// the topology (surfaces, edges, vertices from the patches and the sharp
// creases), the surfaces' areas and curvature, the edges with their angles
// and convexity, the edges' polylines, the sheets of each surface, the search
// trees of the const queries, the thin walls. Brep's constructor runs it.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_BUILDER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_BUILDER_H

#include <CGAL/Semistructured_mesh_3/internal/Brep/brep_corner_normals.h>
#include <CGAL/Semistructured_mesh_3/internal/Brep/build_brep_topology.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

template <class GeomTraits>
class Brep;

namespace internal {

template <class GeomTraits>
class Brep_builder
{
  using B = Brep<GeomTraits>;
  using Reference_mesh = typename B::Reference_mesh;
  using face_descriptor = typename B::face_descriptor;
  using Point_3 = typename B::Point_3;
  using Vector_3 = typename B::Vector_3;
  using Surface = typename B::Surface;
  using Edge = typename B::Edge;
  using Vertex = typename B::Vertex;
  using Face_tree = typename B::Face_tree;
  using Segment_tree = typename B::Segment_tree;
  using Patch_map = typename B::Patch_map;

public:
  explicit Brep_builder(B& brep) : b_(brep) {}

  void run(const std::vector<std::string>& patch_names, const Patch_map& patches)
  {
    const Reference_mesh& mesh = *b_.reference_;
    b_.topology_ =
      internal::build_brep_topology<GeomTraits>(mesh, patches, b_.options_.sharp_angle, b_.options_.corner_angle);
    collect_surfaces(patch_names, patches);
    estimate_curvature(patches);
    build_edges();
    build_edge_polylines();
    build_sheets(patches);
    build_search_trees();
    measure_thin_walls();
  }

private:
  /// The bounding box, and each surface with its faces and area.
  void collect_surfaces(const std::vector<std::string>& patch_names, const Patch_map& patches)
  {
    const Reference_mesh& mesh = *b_.reference_;
    b_.bbox_ = CGAL::Bbox_3();
    for(auto v : mesh.vertices())
      b_.bbox_ += mesh.point(v).bbox();

    b_.surfaces_.resize(patch_names.size());
    for(std::size_t i = 0; i < patch_names.size(); ++i)
      b_.surfaces_[i].name = patch_names[i];
    for(auto f : mesh.faces()) {
      Surface& s = b_.surfaces_[std::size_t(get(patches, f))];
      s.faces.push_back(f);
      s.area += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
    }
  }

  /// The curvature of each surface and face, from the corner normals.
  void estimate_curvature(const Patch_map& patches)
  {
    const Reference_mesh& mesh = *b_.reference_;
    // Curvature estimate on the inner edges of each surface: the change of the
    // smooth normal along the edge over its length (exact 1/r on a cylinder's
    // circumferential edges; flat facets give 0).
    b_.corner_normals_ = internal::corner_normals<GeomTraits>(mesh, b_.topology_.edge_of_mesh_edge);
    face_curvature_.assign(mesh.number_of_faces(), 0.);
    for(auto e : mesh.edges()) {
      if(b_.topology_.edge_of_mesh_edge[std::size_t(e)] >= 0)
        continue;
      const auto h = mesh.halfedge(e);
      const Vector_3 change = b_.corner_normals_[std::size_t(h)] - b_.corner_normals_[std::size_t(mesh.prev(h))];
      const double edge_length =
        std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)))));
      Surface& s = b_.surfaces_[std::size_t(get(patches, mesh.face(h)))];
      const double curvature = std::sqrt(CGAL::to_double(change.squared_length())) / edge_length;
      s.max_curvature = (std::max)(s.max_curvature, curvature);
      for(auto g : {mesh.face(h), mesh.face(mesh.opposite(h))})
        if(g != Reference_mesh::null_face())
          face_curvature_[std::size_t(g)] = (std::max)(face_curvature_[std::size_t(g)], curvature);
    }
  }

  /// The B-rep vertices and edges: points, length, dihedral angles, sharpness, convexity.
  void build_edges()
  {
    const Reference_mesh& mesh = *b_.reference_;
    b_.vertices_.clear();
    for(auto v : b_.topology_.corner_vertices)
      b_.vertices_.push_back(Vertex{mesh.point(v), v, {}});

    b_.edges_.clear();
    for(std::size_t i = 0; i < b_.topology_.edges.size(); ++i) {
      const auto& chain = b_.topology_.edges[i];
      Edge edge;
      edge.surfaces = chain.surfaces;
      edge.start_vertex = chain.start_vertex;
      edge.end_vertex = chain.end_vertex;
      edge.closed = chain.closed;
      edge.reference_vertices.push_back(mesh.source(chain.halfedges.front()));
      for(auto h : chain.halfedges)
        edge.reference_vertices.push_back(mesh.target(h));
      for(auto v : edge.reference_vertices)
        edge.points.push_back(mesh.point(v));
      bool any_convex = false, any_concave = false;
      double max_deviation = 0;
      for(auto h : chain.halfedges) {
        edge.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)),
                                                                        mesh.point(mesh.target(h)))));
        if(mesh.is_border(h) || mesh.is_border(mesh.opposite(h))) {
          edge.dihedral_angles.push_back(0);
          continue;
        }
        const double angle = internal::domain_dihedral_angle_in_degrees<GeomTraits>(mesh, h);
        edge.dihedral_angles.push_back(angle);
        max_deviation = (std::max)(max_deviation, internal::normal_deviation_in_degrees<GeomTraits>(mesh, h));
        any_convex = any_convex || angle > 180;
        any_concave = any_concave || angle < 180;
      }
      edge.min_dihedral_angle = *std::min_element(edge.dihedral_angles.begin(), edge.dihedral_angles.end());
      edge.max_dihedral_angle = *std::max_element(edge.dihedral_angles.begin(), edge.dihedral_angles.end());
      edge.sharp = max_deviation > b_.options_.sharp_angle;
      edge.convexity = any_convex && any_concave ? Edge_convexity::mixed
                       : any_convex              ? Edge_convexity::convex
                       : any_concave             ? Edge_convexity::concave
                                                 : Edge_convexity::flat;
      for(Patch_id s : edge.surfaces)
        if(s >= 0 && std::find(b_.surfaces_[std::size_t(s)].edges.begin(), b_.surfaces_[std::size_t(s)].edges.end(), i) ==
                       b_.surfaces_[std::size_t(s)].edges.end())
          b_.surfaces_[std::size_t(s)].edges.push_back(i);
      if(edge.start_vertex >= 0)
        b_.vertices_[std::size_t(edge.start_vertex)].edges.push_back(i);
      if(edge.end_vertex >= 0)
        b_.vertices_[std::size_t(edge.end_vertex)].edges.push_back(i);
      b_.edges_.push_back(std::move(edge));
    }
  }

  /// Each edge's segments, arc lengths, vertex tangents and curvature.
  void build_edge_polylines()
  {
    // Polyline data for the edge queries: segments, arc lengths, vertex tangents, curvature.
    b_.edge_segments_.assign(b_.edges_.size(), {});
    b_.arc_lengths_.assign(b_.edges_.size(), {});
    b_.vertex_tangents_.assign(b_.edges_.size(), {});
    for(std::size_t i = 0; i < b_.edges_.size(); ++i) {
      Edge& edge = b_.edges_[i];
      const auto& pts = edge.points;
      std::vector<Vector_3> directions;
      b_.arc_lengths_[i].push_back(0);
      for(std::size_t k = 0; k + 1 < pts.size(); ++k) {
        b_.edge_segments_[i].emplace_back(pts[k], pts[k + 1]);
        const Vector_3 d = pts[k + 1] - pts[k];
        const double l = std::sqrt(CGAL::to_double(d.squared_length()));
        b_.arc_lengths_[i].push_back(b_.arc_lengths_[i].back() + l);
        directions.push_back(d / l);
      }
      const std::size_t n = directions.size();
      for(std::size_t k = 0; k <= n; ++k) {
        const bool has_before = k > 0 || edge.closed, has_after = k < n || edge.closed;
        const Vector_3 before = has_before ? directions[(k + n - 1) % n] : Vector_3(0, 0, 0);
        const Vector_3 after = has_after ? directions[k % n] : Vector_3(0, 0, 0);
        b_.vertex_tangents_[i].push_back(before + after);
        if(has_before && has_after) {
          const double mean_length =
            0.5 * (b_.arc_lengths_[i][k == 0 ? n : k] - b_.arc_lengths_[i][k == 0 ? n - 1 : k - 1] +
                   b_.arc_lengths_[i][k == n ? 1 : k + 1] - b_.arc_lengths_[i][k == n ? 0 : k]);
          if(mean_length > 0)
            edge.max_curvature = (std::max)(edge.max_curvature, CGAL::to_double(CGAL::approximate_angle(before, after)) *
                                                                  (CGAL_PI / 180) / mean_length);
        }
      }
    }
  }

  /// The sheets of each surface, their areas and (where a surface has several) trees.
  void build_sheets(const Patch_map& patches)
  {
    const Reference_mesh& mesh = *b_.reference_;
    // Sheets: faces connected across mesh edges that are on no B-rep edge.
    b_.sheet_of_face_.assign(mesh.number_of_faces(), std::size_t(-1));
    b_.sheet_surface_.clear();
    std::vector<std::vector<face_descriptor>> sheet_faces;
    for(auto seed : mesh.faces()) {
      if(b_.sheet_of_face_[std::size_t(seed)] != std::size_t(-1))
        continue;
      const std::size_t k = b_.sheet_surface_.size();
      b_.sheet_surface_.push_back(std::size_t(get(patches, seed)));
      sheet_faces.emplace_back();
      std::vector<face_descriptor> stack{seed};
      b_.sheet_of_face_[std::size_t(seed)] = k;
      while(!stack.empty()) {
        const face_descriptor f = stack.back();
        stack.pop_back();
        sheet_faces[k].push_back(f);
        for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
          if(b_.topology_.edge_of_mesh_edge[std::size_t(mesh.edge(h))] >= 0 || mesh.is_border(mesh.opposite(h)))
            continue;
          const face_descriptor g = mesh.face(mesh.opposite(h));
          if(b_.sheet_of_face_[std::size_t(g)] == std::size_t(-1)) {
            b_.sheet_of_face_[std::size_t(g)] = k;
            stack.push_back(g);
          }
        }
      }
    }
    b_.sheet_areas_.assign(sheet_faces.size(), 0.);
    for(std::size_t k = 0; k < sheet_faces.size(); ++k)
      for(face_descriptor f : sheet_faces[k])
        b_.sheet_areas_[k] += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
    std::vector<std::size_t> sheets_of_surface(b_.surfaces_.size(), 0);
    for(std::size_t s : b_.sheet_surface_)
      ++sheets_of_surface[s];
    b_.sheet_trees_.clear();
    for(std::size_t k = 0; k < b_.sheet_surface_.size(); ++k) {
      b_.sheet_trees_.emplace_back();
      if(sheets_of_surface[b_.sheet_surface_[k]] < 2)
        continue; // the surface's tree serves
      b_.sheet_trees_.back() = std::make_unique<Face_tree>(sheet_faces[k].begin(), sheet_faces[k].end(), mesh);
      b_.sheet_trees_.back()->build();
      b_.sheet_trees_.back()->accelerate_distance_queries();
    }
    b_.sheet_faces_ = std::move(sheet_faces);
  }

  /// The trees of every surface, of all faces and of every edge.
  void build_search_trees()
  {
    const Reference_mesh& mesh = *b_.reference_;
    // Search trees, built now so that the const queries never build anything.
    b_.surface_trees_.clear();
    for(const Surface& s : b_.surfaces_) {
      if(s.faces.empty()) {
        b_.surface_trees_.emplace_back();
        continue;
      }
      b_.surface_trees_.push_back(std::make_unique<Face_tree>(s.faces.begin(), s.faces.end(), mesh));
      b_.surface_trees_.back()->build();
      b_.surface_trees_.back()->accelerate_distance_queries();
    }
    b_.all_faces_tree_ = std::make_unique<Face_tree>(mesh.faces_begin(), mesh.faces_end(), mesh);
    b_.all_faces_tree_->build();
    b_.all_faces_tree_->accelerate_distance_queries();
    b_.edge_trees_.clear();
    for(std::size_t i = 0; i < b_.edges_.size(); ++i) {
      b_.edge_trees_.push_back(std::make_unique<Segment_tree>(b_.edge_segments_[i].begin(), b_.edge_segments_[i].end()));
      b_.edge_trees_.back()->build();
      b_.edge_trees_.back()->accelerate_distance_queries();
    }
  }

  /// The thinnest wall each curved surface faces itself across (its sag bound).
  void measure_thin_walls()
  {
    using Ray_3 = typename GeomTraits::Ray_3;
    const Reference_mesh& mesh = *b_.reference_;
    for(std::size_t s = 0; s < b_.surfaces_.size(); ++s) {
      Surface& surface = b_.surfaces_[s];
      for(face_descriptor f : surface.faces) {
        if(!(face_curvature_[std::size_t(f)] > 0))
          continue; // flat: chords have no sag
        const auto h = mesh.halfedge(f);
        const Point_3 centre = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                              mesh.point(mesh.target(mesh.next(h))));
        const Vector_3 n = b_.face_normal(f); // out of the domain: into the wall
        const auto hit = b_.surface_tree(s).first_intersection(Ray_3(centre, n), [&](face_descriptor g) { return g == f; });
        if(!hit)
          continue;
        const face_descriptor g = hit->second;
        const Point_3* point = boost::get<Point_3>(&hit->first);
        if(point == nullptr || !(b_.face_normal(g) * n < -0.5)) // not the opposite side of a wall
          continue;
        const double thickness = std::sqrt(CGAL::to_double(CGAL::squared_distance(centre, *point)));
        double to_edges = std::numeric_limits<double>::infinity();
        for(std::size_t e : surface.edges)
          to_edges = (std::min)(to_edges, std::sqrt(CGAL::to_double(b_.edge_tree(e).squared_distance(centre))));
        if(!(thickness < 0.25 * to_edges))
          continue; // the wedge along a sharp edge
        const double kappa = (std::max)(face_curvature_[std::size_t(f)], face_curvature_[std::size_t(g)]);
        surface.thin_wall_edge_length = (std::min)(surface.thin_wall_edge_length, std::sqrt(4 * thickness / kappa));
      }
    }
  }

  B& b_;
  std::vector<double> face_curvature_; // by reference face
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BREP_BREP_BUILDER_H
