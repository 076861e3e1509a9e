// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Brep: the discrete B-rep of a tagged surface (paper section II.A): its
// topology (surfaces = patches, edges = patch boundaries and sharp creases as
// polylines, vertices = where edges meet or turn sharply) tied to the
// geometry of the fine reference triangle mesh, with the geometric queries
// the meshing stages need.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_BREP_H
#define CGAL_SEMISTRUCTURED_MESH_3_BREP_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Brep/brep_corner_normals.h>
#include <CGAL/Semistructured_mesh_3/internal/Brep/build_brep_topology.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
/// How the B-rep is found on the reference mesh.
struct Brep_options
{
  /// A mesh edge inside a patch is a crease (part of a B-rep edge) when the
  /// normals of its two faces deviate by more than this angle, in degrees.
  double sharp_angle = 30;
  /// A point of a B-rep edge polyline becomes a B-rep vertex when the
  /// polyline turns there by more than this angle, in degrees.
  double corner_angle = 50;
};

/// \ingroup PkgSemistructuredMesh3Brep
///
/// A discrete B-rep: the solid model of a `Tagged_surface_mesh` (paper
/// section II.A), whose geometry is the surface itself (the *reference mesh*,
/// a fine triangulation of the CAD model).
///
/// - **Surfaces** are the patches: surface `i` is patch `i` of the input, with
///   its name. (A surface may have several connected components.)
/// - **Edges** are the patch boundaries and the creases (mesh edges whose
///   face normals deviate by more than `Brep_options::sharp_angle`), chained
///   into polylines between vertices. Each edge knows the surface on its left
///   (`surfaces[0]`, on the face side of its polyline direction seen from out
///   of the domain) and on its right (`surfaces[1]`); both are the same for a
///   crease inside a patch. An edge with no vertex is a closed loop.
/// - **Sheets** are the pieces of a surface between its B-rep edges (the two
///   sides of a thin wall that ends in a sharp trailing edge, both in one
///   patch, are two sheets). A point moved on a surface is projected onto its
///   own sheet (`closest_point_on_sheet()`), never onto the other side.
/// - **Vertices** are the points where the number of edges is not two, where
///   an edge turns by more than `Brep_options::corner_angle`, or where the
///   pair of surfaces along an edge changes.
///
/// Dihedral angles are measured through the domain: 180 degrees where the
/// two surfaces are flush, above 180 at a convex wall (the domain wraps
/// around the edge), below 180 at a concave one (layers converge). The side
/// is decided by `CGAL::orientation` (exact); the angle values are doubles.
///
/// Construction takes O(n log n) for a reference mesh of n faces (AABB trees
/// per surface and per edge, built eagerly). All queries are `const` and
/// safe to call from several threads at once. A `Brep` can be moved but not
/// copied (its search trees point into its own storage).
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Brep
{
public:
  using Geom_traits = GeomTraits;
  using FT = typename GeomTraits::FT;
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  using Segment_3 = typename GeomTraits::Segment_3;
  using Reference_mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = typename Reference_mesh::Vertex_index;
  using face_descriptor = typename Reference_mesh::Face_index;

  /// A B-rep surface: one patch of the input.
  struct Surface
  {
    std::string name;
    std::vector<face_descriptor> faces; ///< faces of the reference mesh
    std::vector<std::size_t> edges;     ///< B-rep edges on its boundary or inside it
    double area = 0;
    /// Largest curvature (1/radius) estimated on the reference mesh inside the
    /// surface: the change of the smooth normal along an inner edge over its length.
    double max_curvature = 0;
    /// The edge length at which a chord's sag across the curvature stays below
    /// half the thickness of a thin wall whose two sides both belong to this
    /// surface (a splitter or a nacelle wall ending in a sharp trailing edge):
    /// sqrt(4 t / kappa), smallest over the wall, so that the two sides cannot
    /// cross once meshed; infinite for a surface that does not face itself.
    /// Measured along the normal (into the wall) from each curved reference
    /// face to an opposite face of the surface, where the wall is a sheet
    /// (thinner than a quarter of the distance to the B-rep edges of the
    /// surface), not the wedge of a sharp edge, whose sides meet at the edge.
    double thin_wall_edge_length = std::numeric_limits<double>::infinity();
  };

  /// A B-rep edge: a polyline of reference mesh vertices.
  struct Edge
  {
    std::vector<Point_3> points;
    std::vector<vertex_descriptor> reference_vertices;
    std::array<Patch_id, 2> surfaces{{-1, -1}}; ///< left and right surface (-1: border of an open surface)
    int start_vertex = -1, end_vertex = -1;     ///< B-rep vertices; -1 for a closed loop
    bool closed = false;
    double length = 0;
    /// Domain dihedral angle (degrees) along each segment `points[k], points[k+1]`.
    std::vector<double> dihedral_angles;
    double min_dihedral_angle = 180, max_dihedral_angle = 180;
    /// True if the normals deviate by more than the sharp angle somewhere along the edge.
    bool sharp = false;
    Edge_convexity convexity = Edge_convexity::flat;
    /// Largest curvature of the polyline (turn angle over the mean length of the two segments).
    double max_curvature = 0;
    std::size_t number_of_segments() const { return points.size() - 1; }
  };

  /// A B-rep vertex.
  struct Vertex
  {
    Point_3 point;
    vertex_descriptor reference_vertex;
    std::vector<std::size_t> edges; ///< edges starting or ending here (a loop edge twice)
  };

  /// Where a point projects on a surface: the reference face, the closest point
  /// and its barycentric coordinates in the face.
  struct Surface_location
  {
    face_descriptor face;
    Point_3 point;
    std::array<FT, 3> barycentric_coordinates;
  };

  /// Builds the B-rep of `input` (which should be valid: see `IO::read_tagged_surface()`).
  explicit Brep(const Tagged_surface_mesh<GeomTraits>& input, const Brep_options& options = Brep_options())
    : options_(options), reference_(std::make_unique<Reference_mesh>(input.mesh()))
  {
    if(reference_->number_of_faces() == 0)
      throw Input_error("Brep: the surface has no faces");
    if(reference_->has_garbage())
      reference_->collect_garbage();
    else
      exact_geometry_ = input.exact_geometry(); // its triangles are the faces in their order
    const auto patches = reference_->template property_map<face_descriptor, Patch_id>("f:patch").first;
    for(auto f : reference_->faces())
      if(get(patches, f) < 0 || std::size_t(get(patches, f)) >= input.number_of_patches())
        throw Input_error("Brep: face " + std::to_string(std::size_t(f)) + " has patch " +
                          std::to_string(get(patches, f)) + " but there are " +
                          std::to_string(input.number_of_patches()) + " named patches");
    build(input.patch_names(), patches);
  }

  Brep(Brep&&) = default;
  Brep& operator=(Brep&&) = default;
  Brep(const Brep&) = delete;
  Brep& operator=(const Brep&) = delete;

  // ---- topology ------------------------------------------------------------

  std::size_t number_of_surfaces() const { return surfaces_.size(); }
  std::size_t number_of_edges() const { return edges_.size(); }
  std::size_t number_of_vertices() const { return vertices_.size(); }
  const Surface& surface(std::size_t i) const { return surfaces_.at(i); }
  const Edge& edge(std::size_t i) const { return edges_.at(i); }
  const Vertex& vertex(std::size_t i) const { return vertices_.at(i); }
  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  const Brep_options& options() const { return options_; }

  /// The reference mesh, with the face property `"f:patch"` (= surface index).
  const Reference_mesh& reference_mesh() const { return *reference_; }
  /// The B-rep entity a reference vertex lies on: dimension 0 (vertex), 1 (edge) or 2 (surface), and its index.
  int reference_vertex_dimension(vertex_descriptor v) const { return topology_.vertex_dimension[std::size_t(v)]; }
  int reference_vertex_entity(vertex_descriptor v) const { return topology_.vertex_entity[std::size_t(v)]; }
  /// The B-rep edge a reference mesh edge belongs to, or -1.
  int reference_edge_entity(typename Reference_mesh::Edge_index e) const
  {
    return topology_.edge_of_mesh_edge[std::size_t(e)];
  }

  CGAL::Bbox_3 bbox() const { return bbox_; }
  /// Length of the diagonal of the bounding box (the scale for tolerances).
  double bbox_diagonal() const
  {
    return std::sqrt(CGAL::square(bbox_.xmax() - bbox_.xmin()) + CGAL::square(bbox_.ymax() - bbox_.ymin()) +
                     CGAL::square(bbox_.zmax() - bbox_.zmin()));
  }

  // ---- geometry --------------------------------------------------------------

  /// Closest point to `p` on surface `s`, with its reference face and barycentric coordinates.
  Surface_location locate_on_surface(std::size_t s, const Point_3& p) const
  {
    const auto& tree = surface_tree(s);
    const auto [point, face] = tree.closest_point_and_primitive(p);
    return make_location(face, point);
  }

  Point_3 closest_point_on_surface(std::size_t s, const Point_3& p) const { return surface_tree(s).closest_point(p); }

  /// The number of sheets: pieces of the surfaces bounded by B-rep edges.
  std::size_t number_of_sheets() const { return sheet_surface_.size(); }
  /// The sheet of reference face `f`.
  std::size_t sheet_of_reference_face(face_descriptor f) const { return sheet_of_face_[std::size_t(f)]; }
  /// The surface sheet `k` belongs to.
  std::size_t surface_of_sheet(std::size_t k) const { return sheet_surface_.at(k); }
  /// The reference faces of sheet `k`.
  const std::vector<face_descriptor>& sheet_faces(std::size_t k) const { return sheet_faces_.at(k); }
  /// The area of sheet `k` on the reference mesh.
  double sheet_area(std::size_t k) const { return sheet_areas_.at(k); }
  /// The sheet of surface `s` that `p` lies on (or is nearest to).
  std::size_t sheet_at(std::size_t s, const Point_3& p) const
  {
    return sheet_of_face_[std::size_t(surface_tree(s).closest_point_and_primitive(p).second)];
  }
  /// Closest point to `p` on sheet `k`.
  Point_3 closest_point_on_sheet(std::size_t k, const Point_3& p) const
  {
    const std::size_t s = surface_of_sheet(k);
    return sheet_trees_[k] ? sheet_trees_[k]->closest_point(p) : surface_tree(s).closest_point(p);
  }
  /// `target` projected onto the sheet of surface `s` that `source` lies on:
  /// how a point of a surface is moved without jumping to the other side of a
  /// wall thinner than the move.
  Point_3 move_on_surface(std::size_t s, const Point_3& source, const Point_3& target) const
  {
    return closest_point_on_sheet(sheet_at(s, source), target);
  }

  /// The exact geometry the reference mesh approximates (CAD surfaces and
  /// curves: see `Tagged_surface_mesh::exact_geometry()`), or null.
  const std::shared_ptr<const Exact_surface_geometry>& exact_geometry() const { return exact_geometry_; }

  /// The point of the exact surface under surface `s` closest to `p` (through
  /// the reference face `p` projects on), or nothing without exact geometry
  /// or when its projection fails.
  std::optional<Point_3> exact_point_on_surface(std::size_t s, const Point_3& p) const
  {
    if(!exact_geometry_)
      return std::nullopt;
    const auto face = surface_tree(s).closest_point_and_primitive(p).second;
    const auto q = exact_geometry_->project_on_surface(std::size_t(face), {CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                                                           CGAL::to_double(p.z())});
    return q ? std::optional<Point_3>(Point_3((*q)[0], (*q)[1], (*q)[2])) : std::nullopt;
  }

  /// The point of the exact curve under edge `e` closest to `p`, or nothing
  /// without exact geometry, where the edge lies on no curve of the model
  /// (a crease of the tessellation) or when the projection fails.
  std::optional<Point_3> exact_point_on_edge(std::size_t e, const Point_3& p) const
  {
    if(!exact_geometry_)
      return std::nullopt;
    const auto [k, t, point] = locate_on_edge(e, p);
    (void)t;
    (void)point;
    const auto as_array = [](const Point_3& q) {
      return Exact_surface_geometry::Point{{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    };
    const auto& points = edges_[e].points;
    const auto q = exact_geometry_->project_on_curve(as_array(points[k]), as_array(points[k + 1]), as_array(p));
    return q ? std::optional<Point_3>(Point_3((*q)[0], (*q)[1], (*q)[2])) : std::nullopt;
  }

  /// The surface nearest to `p` and the closest point on it.
  std::pair<std::size_t, Point_3> closest_point_on_any_surface(const Point_3& p) const
  {
    const auto [point, face] = all_faces_tree_->closest_point_and_primitive(p);
    return {std::size_t(get(patch_map(), face)), point};
  }

  /// Squared distance from `p` to the reference surface.
  FT squared_distance_to_reference(const Point_3& p) const { return all_faces_tree_->squared_distance(p); }

  /// The smooth unit normal of surface `s` at its point closest to `p`:
  /// the corner normals of the reference face interpolated with the
  /// barycentric coordinates (normals are not averaged across sharp edges).
  Vector_3 normal(std::size_t s, const Point_3& p) const { return normal(locate_on_surface(s, p)); }

  Vector_3 normal(const Surface_location& location) const
  {
    const auto h = reference_->halfedge(location.face); // corners at target(h), target(next), target(next(next))
    const auto& w = location.barycentric_coordinates;
    // barycentric coordinates follow source(h), target(h), target(next(h)) (see make_location)
    const auto h0 = reference_->prev(h), h1 = h, h2 = reference_->next(h);
    Vector_3 n = corner_normals_[std::size_t(h0)] * w[0] + corner_normals_[std::size_t(h1)] * w[1] +
                 corner_normals_[std::size_t(h2)] * w[2];
    const double length = std::sqrt(CGAL::to_double(n.squared_length()));
    return length > 0 ? n / length : face_normal(location.face);
  }

  /// The unit normal of the flat reference face `f`.
  Vector_3 face_normal(face_descriptor f) const
  {
    const auto h = reference_->halfedge(f);
    const Point_3& a = reference_->point(reference_->source(h));
    const Point_3& b = reference_->point(reference_->target(h));
    const Point_3& c = reference_->point(reference_->target(reference_->next(h)));
    const Vector_3 n = CGAL::cross_product(b - a, c - a);
    return n / std::sqrt(CGAL::to_double(n.squared_length()));
  }

  /// Closest point to `p` on edge `e`.
  Point_3 closest_point_on_edge(std::size_t e, const Point_3& p) const { return edge_tree(e).closest_point(p); }

  /// Arc length along edge `e` (from `points[0]`) of its point closest to `p`.
  double arc_length_on_edge(std::size_t e, const Point_3& p) const
  {
    const auto [k, t, point] = locate_on_edge(e, p);
    (void)point;
    return arc_lengths_[e][k] + t * (arc_lengths_[e][k + 1] - arc_lengths_[e][k]);
  }

  /// The point of edge `e` at arc length `s` (clamped to [0, length]).
  Point_3 point_on_edge(std::size_t e, double s) const
  {
    const auto& lengths = arc_lengths_.at(e);
    const auto& points = edges_[e].points;
    s = (std::max)(0.0, (std::min)(s, lengths.back()));
    std::size_t k = std::size_t(std::upper_bound(lengths.begin(), lengths.end(), s) - lengths.begin());
    k = k == 0 ? 0 : (std::min)(k - 1, points.size() - 2);
    const double span = lengths[k + 1] - lengths[k];
    const double t = span > 0 ? (s - lengths[k]) / span : 0;
    if(t <= 0)
      return points[k];
    if(t >= 1)
      return points[k + 1];
    return points[k] + (points[k + 1] - points[k]) * t;
  }

  /// The unit tangent of edge `e` (in its polyline direction) at its point
  /// closest to `p`, interpolated between the vertex tangents of the polyline.
  Vector_3 tangent(std::size_t e, const Point_3& p) const
  {
    const auto [k, t, point] = locate_on_edge(e, p);
    (void)point;
    const Vector_3 v = vertex_tangents_[e][k] * (1 - t) + vertex_tangents_[e][k + 1] * t;
    const double length = std::sqrt(CGAL::to_double(v.squared_length()));
    if(length > 0)
      return v / length;
    const Vector_3 d = edges_[e].points[k + 1] - edges_[e].points[k];
    return d / std::sqrt(CGAL::to_double(d.squared_length()));
  }

  /// The domain dihedral angle (degrees) of edge `e` at its point closest to `p`.
  double dihedral_angle(std::size_t e, const Point_3& p) const
  {
    const auto [k, t, point] = locate_on_edge(e, p);
    (void)t;
    (void)point;
    return edges_[e].dihedral_angles[k];
  }

private:
  using Face_primitive = CGAL::AABB_face_graph_triangle_primitive<Reference_mesh>;
  using Face_tree = CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Face_primitive>>;
  using Segment_iterator = typename std::vector<Segment_3>::const_iterator;
  using Segment_primitive = CGAL::AABB_segment_primitive<GeomTraits, Segment_iterator>;
  using Segment_tree = CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Segment_primitive>>;
  using Patch_map = typename Reference_mesh::template Property_map<face_descriptor, Patch_id>;

  Patch_map patch_map() const
  {
    return reference_->template property_map<face_descriptor, Patch_id>("f:patch").first;
  }

  const Face_tree& surface_tree(std::size_t s) const
  {
    if(s >= surface_trees_.size() || !surface_trees_[s])
      throw Error("Brep: surface " + std::to_string(s) + " does not exist or has no faces");
    return *surface_trees_[s];
  }

  const Segment_tree& edge_tree(std::size_t e) const
  {
    if(e >= edge_trees_.size())
      throw Error("Brep: there is no edge " + std::to_string(e));
    return *edge_trees_[e];
  }

  /// Segment index, parameter in [0,1] on it, and closest point on edge `e`.
  std::tuple<std::size_t, double, Point_3> locate_on_edge(std::size_t e, const Point_3& p) const
  {
    const auto [point, segment] = edge_tree(e).closest_point_and_primitive(p);
    const std::size_t k = std::size_t(segment - edge_segments_[e].begin());
    const Segment_3& s = *segment;
    const Vector_3 d = s.target() - s.source();
    const double dd = CGAL::to_double(d.squared_length());
    const double t = dd > 0 ? (std::max)(0.0, (std::min)(1.0, CGAL::to_double((point - s.source()) * d) / dd)) : 0;
    return {k, t, point};
  }

  Surface_location make_location(face_descriptor f, const Point_3& point) const
  {
    const auto h = reference_->halfedge(f);
    const Point_3& a = reference_->point(reference_->source(h));
    const Point_3& b = reference_->point(reference_->target(h));
    const Point_3& c = reference_->point(reference_->target(reference_->next(h)));
    auto w = CGAL::Polygon_mesh_processing::barycentric_coordinates(a, b, c, point, GeomTraits());
    for(auto& x : w) // the closest point lies in the triangle: clamp rounding
      x = (std::max)(FT(0), x);
    const FT sum = w[0] + w[1] + w[2];
    for(auto& x : w)
      x = x / sum;
    return Surface_location{f, point, w};
  }

  void build(const std::vector<std::string>& patch_names, const Patch_map& patches)
  {
    const Reference_mesh& mesh = *reference_;
    topology_ = internal::build_brep_topology<GeomTraits>(mesh, patches, options_.sharp_angle, options_.corner_angle);
    bbox_ = CGAL::Bbox_3();
    for(auto v : mesh.vertices())
      bbox_ += mesh.point(v).bbox();

    surfaces_.resize(patch_names.size());
    for(std::size_t i = 0; i < patch_names.size(); ++i)
      surfaces_[i].name = patch_names[i];
    for(auto f : mesh.faces()) {
      Surface& s = surfaces_[std::size_t(get(patches, f))];
      s.faces.push_back(f);
      s.area += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
    }
    // Curvature estimate on the inner edges of each surface: the change of the
    // smooth normal along the edge over its length (exact 1/r on a cylinder's
    // circumferential edges; flat facets give 0).
    corner_normals_ = internal::corner_normals<GeomTraits>(mesh, topology_.edge_of_mesh_edge);
    std::vector<double> face_curvature(mesh.number_of_faces(), 0.);
    for(auto e : mesh.edges()) {
      if(topology_.edge_of_mesh_edge[std::size_t(e)] >= 0)
        continue;
      const auto h = mesh.halfedge(e);
      const Vector_3 change = corner_normals_[std::size_t(h)] - corner_normals_[std::size_t(mesh.prev(h))];
      const double edge_length =
        std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)))));
      Surface& s = surfaces_[std::size_t(get(patches, mesh.face(h)))];
      const double curvature = std::sqrt(CGAL::to_double(change.squared_length())) / edge_length;
      s.max_curvature = (std::max)(s.max_curvature, curvature);
      for(auto g : {mesh.face(h), mesh.face(mesh.opposite(h))})
        if(g != Reference_mesh::null_face())
          face_curvature[std::size_t(g)] = (std::max)(face_curvature[std::size_t(g)], curvature);
    }

    vertices_.clear();
    for(auto v : topology_.corner_vertices)
      vertices_.push_back(Vertex{mesh.point(v), v, {}});

    edges_.clear();
    for(std::size_t i = 0; i < topology_.edges.size(); ++i) {
      const auto& chain = topology_.edges[i];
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
      edge.sharp = max_deviation > options_.sharp_angle;
      edge.convexity = any_convex && any_concave ? Edge_convexity::mixed
                       : any_convex              ? Edge_convexity::convex
                       : any_concave             ? Edge_convexity::concave
                                                 : Edge_convexity::flat;
      for(Patch_id s : edge.surfaces)
        if(s >= 0 && std::find(surfaces_[std::size_t(s)].edges.begin(), surfaces_[std::size_t(s)].edges.end(), i) ==
                       surfaces_[std::size_t(s)].edges.end())
          surfaces_[std::size_t(s)].edges.push_back(i);
      if(edge.start_vertex >= 0)
        vertices_[std::size_t(edge.start_vertex)].edges.push_back(i);
      if(edge.end_vertex >= 0)
        vertices_[std::size_t(edge.end_vertex)].edges.push_back(i);
      edges_.push_back(std::move(edge));
    }

    // Polyline data for the edge queries: segments, arc lengths, vertex tangents, curvature.
    edge_segments_.assign(edges_.size(), {});
    arc_lengths_.assign(edges_.size(), {});
    vertex_tangents_.assign(edges_.size(), {});
    for(std::size_t i = 0; i < edges_.size(); ++i) {
      Edge& edge = edges_[i];
      const auto& pts = edge.points;
      std::vector<Vector_3> directions;
      arc_lengths_[i].push_back(0);
      for(std::size_t k = 0; k + 1 < pts.size(); ++k) {
        edge_segments_[i].emplace_back(pts[k], pts[k + 1]);
        const Vector_3 d = pts[k + 1] - pts[k];
        const double l = std::sqrt(CGAL::to_double(d.squared_length()));
        arc_lengths_[i].push_back(arc_lengths_[i].back() + l);
        directions.push_back(d / l);
      }
      const std::size_t n = directions.size();
      for(std::size_t k = 0; k <= n; ++k) {
        const bool has_before = k > 0 || edge.closed, has_after = k < n || edge.closed;
        const Vector_3 before = has_before ? directions[(k + n - 1) % n] : Vector_3(0, 0, 0);
        const Vector_3 after = has_after ? directions[k % n] : Vector_3(0, 0, 0);
        vertex_tangents_[i].push_back(before + after);
        if(has_before && has_after) {
          const double c = (std::max)(-1.0, (std::min)(1.0, CGAL::to_double(before * after)));
          const double mean_length =
            0.5 * (arc_lengths_[i][k == 0 ? n : k] - arc_lengths_[i][k == 0 ? n - 1 : k - 1] +
                   arc_lengths_[i][k == n ? 1 : k + 1] - arc_lengths_[i][k == n ? 0 : k]);
          if(mean_length > 0)
            edge.max_curvature = (std::max)(edge.max_curvature, std::acos(c) / mean_length);
        }
      }
    }

    // Sheets: faces connected across mesh edges that are on no B-rep edge.
    sheet_of_face_.assign(mesh.number_of_faces(), std::size_t(-1));
    sheet_surface_.clear();
    std::vector<std::vector<face_descriptor>> sheet_faces;
    for(auto seed : mesh.faces()) {
      if(sheet_of_face_[std::size_t(seed)] != std::size_t(-1))
        continue;
      const std::size_t k = sheet_surface_.size();
      sheet_surface_.push_back(std::size_t(get(patches, seed)));
      sheet_faces.emplace_back();
      std::vector<face_descriptor> stack{seed};
      sheet_of_face_[std::size_t(seed)] = k;
      while(!stack.empty()) {
        const face_descriptor f = stack.back();
        stack.pop_back();
        sheet_faces[k].push_back(f);
        for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
          if(topology_.edge_of_mesh_edge[std::size_t(mesh.edge(h))] >= 0 || mesh.is_border(mesh.opposite(h)))
            continue;
          const face_descriptor g = mesh.face(mesh.opposite(h));
          if(sheet_of_face_[std::size_t(g)] == std::size_t(-1)) {
            sheet_of_face_[std::size_t(g)] = k;
            stack.push_back(g);
          }
        }
      }
    }
    sheet_areas_.assign(sheet_faces.size(), 0.);
    for(std::size_t k = 0; k < sheet_faces.size(); ++k)
      for(face_descriptor f : sheet_faces[k])
        sheet_areas_[k] += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
    std::vector<std::size_t> sheets_of_surface(surfaces_.size(), 0);
    for(std::size_t s : sheet_surface_)
      ++sheets_of_surface[s];
    sheet_trees_.clear();
    for(std::size_t k = 0; k < sheet_surface_.size(); ++k) {
      sheet_trees_.emplace_back();
      if(sheets_of_surface[sheet_surface_[k]] < 2)
        continue; // the surface's tree serves
      sheet_trees_.back() = std::make_unique<Face_tree>(sheet_faces[k].begin(), sheet_faces[k].end(), mesh);
      sheet_trees_.back()->build();
      sheet_trees_.back()->accelerate_distance_queries();
    }
    sheet_faces_ = std::move(sheet_faces);

    // Search trees, built now so that the const queries never build anything.
    surface_trees_.clear();
    for(const Surface& s : surfaces_) {
      if(s.faces.empty()) {
        surface_trees_.emplace_back();
        continue;
      }
      surface_trees_.push_back(std::make_unique<Face_tree>(s.faces.begin(), s.faces.end(), mesh));
      surface_trees_.back()->build();
      surface_trees_.back()->accelerate_distance_queries();
    }
    all_faces_tree_ = std::make_unique<Face_tree>(mesh.faces_begin(), mesh.faces_end(), mesh);
    all_faces_tree_->build();
    all_faces_tree_->accelerate_distance_queries();
    edge_trees_.clear();
    for(std::size_t i = 0; i < edges_.size(); ++i) {
      edge_trees_.push_back(std::make_unique<Segment_tree>(edge_segments_[i].begin(), edge_segments_[i].end()));
      edge_trees_.back()->build();
      edge_trees_.back()->accelerate_distance_queries();
    }
    measure_thin_walls(face_curvature);
  }

  void measure_thin_walls(const std::vector<double>& face_curvature)
  {
    using Ray_3 = typename GeomTraits::Ray_3;
    const Reference_mesh& mesh = *reference_;
    for(std::size_t s = 0; s < surfaces_.size(); ++s) {
      Surface& surface = surfaces_[s];
      for(face_descriptor f : surface.faces) {
        if(!(face_curvature[std::size_t(f)] > 0))
          continue; // flat: chords have no sag
        const auto h = mesh.halfedge(f);
        const Point_3 centre = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                              mesh.point(mesh.target(mesh.next(h))));
        const Vector_3 n = face_normal(f); // out of the domain: into the wall
        const auto hit = surface_tree(s).first_intersection(Ray_3(centre, n), [&](face_descriptor g) { return g == f; });
        if(!hit)
          continue;
        const face_descriptor g = hit->second;
        const Point_3* point = boost::get<Point_3>(&hit->first);
        if(point == nullptr || !(face_normal(g) * n < -0.5)) // not the opposite side of a wall
          continue;
        const double thickness = std::sqrt(CGAL::to_double(CGAL::squared_distance(centre, *point)));
        double to_edges = std::numeric_limits<double>::infinity();
        for(std::size_t e : surface.edges)
          to_edges = (std::min)(to_edges, std::sqrt(CGAL::to_double(edge_tree(e).squared_distance(centre))));
        if(!(thickness < 0.25 * to_edges))
          continue; // the wedge along a sharp edge
        const double kappa = (std::max)(face_curvature[std::size_t(f)], face_curvature[std::size_t(g)]);
        surface.thin_wall_edge_length = (std::min)(surface.thin_wall_edge_length, std::sqrt(4 * thickness / kappa));
      }
    }
  }

  Brep_options options_;
  std::unique_ptr<Reference_mesh> reference_;
  std::shared_ptr<const Exact_surface_geometry> exact_geometry_;
  internal::Brep_topology<Point_3> topology_;
  CGAL::Bbox_3 bbox_;
  std::vector<Surface> surfaces_;
  std::vector<Edge> edges_;
  std::vector<Vertex> vertices_;
  std::vector<Vector_3> corner_normals_;
  std::vector<std::vector<Segment_3>> edge_segments_;
  std::vector<std::vector<double>> arc_lengths_;
  std::vector<std::vector<Vector_3>> vertex_tangents_;
  std::vector<std::unique_ptr<Face_tree>> surface_trees_;
  std::vector<std::size_t> sheet_of_face_, sheet_surface_;
  std::vector<std::vector<face_descriptor>> sheet_faces_;
  std::vector<double> sheet_areas_;
  std::vector<std::unique_ptr<Face_tree>> sheet_trees_; // empty where the surface has one sheet
  std::unique_ptr<Face_tree> all_faces_tree_;
  std::vector<std::unique_ptr<Segment_tree>> edge_trees_;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_BREP_H
