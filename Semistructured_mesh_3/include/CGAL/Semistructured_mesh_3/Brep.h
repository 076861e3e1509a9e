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
#include <CGAL/Semistructured_mesh_3/internal/Brep/Brep_builder.h>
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
  friend class internal::Brep_builder<GeomTraits>;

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
    internal::Brep_builder<GeomTraits>(*this).run(patch_names, patches);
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
