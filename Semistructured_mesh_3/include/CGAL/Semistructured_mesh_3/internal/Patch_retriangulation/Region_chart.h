// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Region_chart: the 2D chart in which a region of a patch is re-triangulated
// (user manual, "Re-triangulating the patches next to the layers"). A region
// that is nearly flat is projected onto the plane of its mean normal, as an
// affine map keeps the Delaunay triangulation of the plane that of the patch.
// A curved region (a casing, a duct wall, a strip along a bend) is
// parameterised by least-squares conformal maps (CGAL's LSCM, free border):
// conformal, so the Delaunay rule in the chart still means well-shaped
// triangles on the surface. A band closed around an axis, which neither a
// plane nor LSCM unrolls, is mapped by mean value coordinates with its
// longest border on a circle and its other borders closed by fans (one to
// one by construction, and nearly conformal on well-shaped triangles). A
// chart is accepted only if every face of the region keeps its orientation
// in it (exact orientation test).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_REGION_CHART_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_REGION_CHART_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Patch_retriangulation {

/// How a chart was made.
enum class Chart_kind
{
  plane,         ///< projection onto the plane of the region's mean normal
  parameterised  ///< least-squares conformal map of the region's triangles
};

template <class K, class Mesh>
class Region_chart
{
  using Point_2 = typename K::Point_2;
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  using Triangle_3 = typename K::Triangle_3;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using face_descriptor = typename Mesh::Face_index;
  using Local_mesh = CGAL::Surface_mesh<Point_3>;
  using Local_tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Local_mesh>>>;
  using Flat_iterator = typename std::vector<Triangle_3>::const_iterator;
  using Flat_tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Flat_iterator>>>;

public:
  /// The plane chart of `region`, if every face of it keeps its orientation
  /// in the plane of the region's mean (area-weighted) normal and its normal
  /// makes with that one an angle whose cosine is at least `min_cosine`.
  static std::optional<Region_chart> plane(const Mesh& mesh, const std::vector<face_descriptor>& region,
                                           double min_cosine)
  {
    Region_chart chart;
    chart.kind_ = Chart_kind::plane;
    Vector_3 normal(0, 0, 0);
    for(face_descriptor f : region) {
      const auto q = corners(mesh, f);
      chart.origin_ = q[0];
      normal = normal + CGAL::cross_product(q[1] - q[0], q[2] - q[0]);
    }
    const double length = std::sqrt(CGAL::to_double(normal.squared_length()));
    if(!(length > 0))
      return std::nullopt;
    const Vector_3 n = normal / length;
    const Vector_3 axis = std::abs(CGAL::to_double(n.x())) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
    Vector_3 e1 = axis - (axis * n) * n;
    e1 = e1 / std::sqrt(CGAL::to_double(e1.squared_length()));
    chart.e1_ = e1;
    chart.e2_ = CGAL::cross_product(n, e1);
    chart.normal_ = n;
    for(face_descriptor f : region) {
      const auto q = corners(mesh, f);
      const Vector_3 face_normal = CGAL::cross_product(q[1] - q[0], q[2] - q[0]);
      const double face_length = std::sqrt(CGAL::to_double(face_normal.squared_length()));
      if(!(face_length > 0) || CGAL::to_double(face_normal * n) < min_cosine * face_length)
        return std::nullopt;
      if(CGAL::orientation(chart(q[0]), chart(q[1]), chart(q[2])) != CGAL::LEFT_TURN)
        return std::nullopt;
    }
    return chart;
  }

  /// The least-squares conformal chart of `region` (which must be connected
  /// and have a border), scaled to the region's area, counterclockwise where
  /// the faces point out of the domain; none if a face flips in it.
  static std::optional<Region_chart> parameterised(const Mesh& mesh, const std::vector<face_descriptor>& region)
  {
    namespace SMP = CGAL::Surface_mesh_parameterization;
    auto chart = std::make_optional<Region_chart>();
    chart->kind_ = Chart_kind::parameterised;
    chart->local_ = std::make_shared<Local_mesh>();
    Local_mesh& local = *chart->local_;
    std::unordered_map<std::size_t, typename Local_mesh::Vertex_index> local_of;
    for(face_descriptor f : region) {
      std::array<typename Local_mesh::Vertex_index, 3> t;
      std::size_t k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        auto found = local_of.find(std::size_t(v));
        if(found == local_of.end()) {
          found = local_of.emplace(std::size_t(v), local.add_vertex(mesh.point(v))).first;
          chart->surface_vertex_.push_back(v);
        }
        t[k++] = found->second;
      }
      if(local.add_face(t[0], t[1], t[2]) == Local_mesh::null_face())
        return std::nullopt; // not a manifold piece of surface
    }
    const std::size_t region_faces = local.number_of_faces(), region_vertices = local.number_of_vertices();
    const auto border = CGAL::Polygon_mesh_processing::longest_border(local).first;
    if(border == Local_mesh::null_halfedge())
      return std::nullopt; // a closed region has no chart
    auto uv = local.template add_property_map<typename Local_mesh::Vertex_index, Point_2>("v:uv").first;
    if(SMP::parameterize(local, SMP::LSCM_parameterizer_3<Local_mesh>(), border, uv) == SMP::OK &&
       chart->take(uv, region_faces, region_vertices))
      return chart;
    // A band closed around an axis (an annulus) has no free conformal map
    // that LSCM finds: its other borders are closed by a fan around a vertex
    // of their own (a topological disk then), the longest border is fixed on
    // a circle, and the mean value coordinates map the disk one to one
    // (Floater's theorem: positive weights, convex border).
    std::vector<typename Local_mesh::Halfedge_index> others;
    std::vector<bool> seen(local.number_of_halfedges(), false);
    for(auto h : local.halfedges())
      if(local.is_border(h) && !seen[std::size_t(h)]) {
        bool is_longest = false;
        for(auto g : CGAL::halfedges_around_face(h, local)) {
          seen[std::size_t(g)] = true;
          is_longest = is_longest || g == border;
        }
        if(!is_longest)
          others.push_back(h);
      }
    for(auto h : others) {
      std::vector<typename Local_mesh::Halfedge_index> loop;
      double x = 0, y = 0, z = 0;
      for(auto g : CGAL::halfedges_around_face(h, local)) {
        loop.push_back(g);
        const Point_3& q = local.point(local.source(g));
        x += CGAL::to_double(q.x());
        y += CGAL::to_double(q.y());
        z += CGAL::to_double(q.z());
      }
      const double count = double(loop.size());
      const auto cone = local.add_vertex(Point_3(x / count, y / count, z / count));
      for(auto g : loop)
        if(local.add_face(local.source(g), local.target(g), cone) == Local_mesh::null_face())
          return std::nullopt;
    }
    if(SMP::parameterize(local, SMP::Mean_value_coordinates_parameterizer_3<Local_mesh>(), border, uv) == SMP::OK &&
       chart->take(uv, region_faces, region_vertices))
      return chart;
    return std::nullopt;
  }

  Chart_kind kind() const { return kind_; }
  /// The normal of the plane (plane charts).
  const Vector_3& normal() const { return normal_; }

  /// The chart point of vertex `v` of the region.
  Point_2 operator()(const Mesh& mesh, vertex_descriptor v) const
  {
    if(kind_ == Chart_kind::plane)
      return (*this)(mesh.point(v));
    const auto found = local_of_surface_vertex_.find(std::size_t(v));
    return found != local_of_surface_vertex_.end() ? uv_[std::size_t(found->second)] : (*this)(mesh.point(v));
  }

  /// The chart point of a point on or near the region: in a parameterised
  /// chart, that of its closest point on the region's triangles.
  Point_2 operator()(const Point_3& q) const
  {
    if(kind_ == Chart_kind::plane)
      return Point_2((q - origin_) * e1_, (q - origin_) * e2_);
    const auto [closest, f] = tree_->closest_point_and_primitive(q);
    const auto t = local_corners(*local_, f);
    const auto w = barycentric(local_->point(t[0]), local_->point(t[1]), local_->point(t[2]), closest);
    return combine(uv_[std::size_t(t[0])], uv_[std::size_t(t[1])], uv_[std::size_t(t[2])], w);
  }

  /// The point of the plane (plane chart), or of the region's triangles
  /// (parameterised chart), at chart point `q`.
  Point_3 point(const Point_2& q) const
  {
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y());
    if(kind_ == Chart_kind::plane)
      return origin_ + x * e1_ + y * e2_;
    const Point_3 query = lift_2(q);
    const auto found = flat_tree_->closest_point_and_primitive(query);
    const std::size_t i = std::size_t(found.second - flat_triangles_->begin());
    const Triangle_3& flat = (*flat_triangles_)[i];
    const auto w = barycentric(flat[0], flat[1], flat[2], found.first);
    const auto t = local_corners(*local_, flat_faces_[i]);
    const Point_3 &a = local_->point(t[0]), &b = local_->point(t[1]), &c = local_->point(t[2]);
    return Point_3(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y(),
                   w[0] * a.z() + w[1] * b.z() + w[2] * c.z());
  }

private:
  // Takes the parameterisation `uv` of the first `faces` faces and `vertices`
  // vertices of the local mesh (the region) as the chart, at the region's
  // scale (distances in it compare with lengths on the surface) and
  // counterclockwise; false if a face of the region flips in it.
  template <class UV_map>
  bool take(const UV_map& uv, std::size_t faces, std::size_t vertices)
  {
    const Local_mesh& local = *local_;
    double area_3 = 0, area_2 = 0;
    for(std::size_t i = 0; i < faces; ++i) {
      const auto t = local_corners(local, typename Local_mesh::Face_index(typename Local_mesh::size_type(i)));
      area_3 += std::sqrt(CGAL::to_double(CGAL::squared_area(local.point(t[0]), local.point(t[1]), local.point(t[2]))));
      area_2 += CGAL::to_double(CGAL::area(get(uv, t[0]), get(uv, t[1]), get(uv, t[2])));
    }
    if(!(area_3 > 0) || !(std::abs(area_2) > 0) || !std::isfinite(area_2))
      return false;
    const double scale = std::sqrt(area_3 / std::abs(area_2)), mirror = area_2 < 0 ? -1 : 1;
    uv_.assign(vertices, Point_2(0, 0));
    local_of_surface_vertex_.clear();
    for(std::size_t i = 0; i < vertices; ++i) {
      const typename Local_mesh::Vertex_index v{typename Local_mesh::size_type(i)};
      const Point_2& q = get(uv, v);
      uv_[i] = Point_2(mirror * scale * CGAL::to_double(q.x()), scale * CGAL::to_double(q.y()));
      local_of_surface_vertex_.emplace(std::size_t(surface_vertex_[i]), v);
    }
    flat_triangles_ = std::make_shared<std::vector<Triangle_3>>();
    flat_faces_.clear();
    for(std::size_t i = 0; i < faces; ++i) {
      const typename Local_mesh::Face_index f{typename Local_mesh::size_type(i)};
      const auto t = local_corners(local, f);
      const Point_2 &a = uv_[std::size_t(t[0])], &b = uv_[std::size_t(t[1])], &c = uv_[std::size_t(t[2])];
      if(CGAL::orientation(a, b, c) != CGAL::LEFT_TURN)
        return false;
      flat_triangles_->push_back(Triangle_3(lift_2(a), lift_2(b), lift_2(c)));
      flat_faces_.push_back(f);
    }
    tree_ = std::make_shared<Local_tree>(flat_faces_.begin(), flat_faces_.end(), local);
    flat_tree_ = std::make_shared<Flat_tree>(flat_triangles_->begin(), flat_triangles_->end());
    return true;
  }

  static std::array<Point_3, 3> corners(const Mesh& mesh, face_descriptor f)
  {
    std::array<Point_3, 3> q;
    std::size_t k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      q[k++] = mesh.point(v);
    return q;
  }

  static std::array<typename Local_mesh::Vertex_index, 3> local_corners(const Local_mesh& local,
                                                                        typename Local_mesh::Face_index f)
  {
    const auto h = local.halfedge(f);
    return {{local.source(h), local.target(h), local.target(local.next(h))}};
  }

  static Point_3 lift_2(const Point_2& q) { return Point_3(q.x(), q.y(), 0); }

  // barycentric coordinates of `p` (a point of the triangle's plane, or near it) in triangle (a, b, c)
  static std::array<double, 3> barycentric(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& p)
  {
    const Vector_3 u = b - a, v = c - a, w = p - a;
    const double uu = CGAL::to_double(u * u), uv = CGAL::to_double(u * v), vv = CGAL::to_double(v * v),
                 wu = CGAL::to_double(w * u), wv = CGAL::to_double(w * v);
    const double det = uu * vv - uv * uv;
    if(!(det > 0))
      return {{1, 0, 0}};
    double s = (vv * wu - uv * wv) / det, t = (uu * wv - uv * wu) / det;
    s = (std::max)(0.0, s);
    t = (std::max)(0.0, t);
    const double sum = s + t;
    if(sum > 1) {
      s /= sum;
      t /= sum;
    }
    return {{1 - s - t, s, t}};
  }

  static Point_2 combine(const Point_2& a, const Point_2& b, const Point_2& c, const std::array<double, 3>& w)
  {
    return Point_2(w[0] * CGAL::to_double(a.x()) + w[1] * CGAL::to_double(b.x()) + w[2] * CGAL::to_double(c.x()),
                   w[0] * CGAL::to_double(a.y()) + w[1] * CGAL::to_double(b.y()) + w[2] * CGAL::to_double(c.y()));
  }

  Chart_kind kind_ = Chart_kind::plane;
  // plane chart
  Point_3 origin_ = Point_3(0, 0, 0);
  Vector_3 e1_, e2_, normal_;
  // parameterised chart
  std::shared_ptr<Local_mesh> local_;
  std::vector<vertex_descriptor> surface_vertex_; // local vertex -> vertex of the surface mesh
  std::unordered_map<std::size_t, typename Local_mesh::Vertex_index> local_of_surface_vertex_;
  std::vector<Point_2> uv_;
  // the chart's triangles at z = 0, for locating chart points (shared: the tree points into them)
  std::shared_ptr<std::vector<Triangle_3>> flat_triangles_ = std::make_shared<std::vector<Triangle_3>>();
  std::vector<typename Local_mesh::Face_index> flat_faces_;
  std::shared_ptr<Local_tree> tree_;
  std::shared_ptr<Flat_tree> flat_tree_;
};

} // namespace Patch_retriangulation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_REGION_CHART_H
