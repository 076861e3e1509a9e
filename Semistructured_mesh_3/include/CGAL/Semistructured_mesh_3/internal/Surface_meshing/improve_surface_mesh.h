// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A last pass on a classified surface mesh that raises its smallest angles:
// edge flips inside a surface and vertex moves (to the mean of the
// neighbours, then back onto the B-rep entity: surface vertices on their
// surface, edge vertices along their edge), each one kept only if it raises
// the smallest angle of the triangles it touches and turns none of them by
// more than 45 degrees. Where a triangle keeps an angle below 20 degrees off
// B-rep vertices (next to a sharp edge, where Mesh_3 leaves thin fans), its
// vertices and their neighbours are then moved by a pattern search that
// maximises the smallest angle off B-rep vertices around each one: along the
// edge for an edge vertex, in the tangent plane then back onto the surface
// for a surface vertex, never onto the other side of a thin wall. Vertices of
// good triangles are left alone (see search_pass()). B-rep vertices and the
// chains of mesh edges on B-rep edges are never changed, so the
// classification stays exact. Neither remeshing nor Mesh_3 control the
// angles next to feature edges; this pass does.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_IMPROVE_SURFACE_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_IMPROVE_SURFACE_MESH_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Brep/brep_edge_of_segment.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class K>
class Surface_mesh_improver
{
  using Mesh = typename Classified_surface_mesh<K>::Mesh;
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  using face_descriptor = typename Mesh::Face_index;

public:
  Surface_mesh_improver(const Brep<K>& brep, Classified_surface_mesh<K>& out)
    : brep_(brep), out_(out), mesh_(out.mesh())
  {
    is_feature_.assign(mesh_.number_of_edges(), false);
    for(auto e : mesh_.edges()) {
      const auto h = mesh_.halfedge(e);
      const auto o = mesh_.opposite(h);
      is_feature_[std::size_t(e)] = mesh_.is_border(h) || mesh_.is_border(o) ||
                                    out_.patch(mesh_.face(h)) != out_.patch(mesh_.face(o)) ||
                                    brep_edge_of_segment(brep_, out_, mesh_.source(h), mesh_.target(h)) >= 0;
    }
  }

  void run(unsigned int rounds)
  {
    unsettled_.assign(mesh_.number_of_vertices() + mesh_.number_of_removed_vertices(), 1);
    for(unsigned int r = 0; r < rounds; ++r) {
      const std::size_t flips = flip_pass();
      const std::size_t moves = smooth_pass();
      if(flips == 0 && moves == 0)
        break;
    }
    for(unsigned int r = 0; r < rounds; ++r) {
      const std::size_t moves = search_pass();
      const std::size_t flips = flip_pass();
      if(flips == 0 && moves == 0)
        break;
    }
  }

private:
  static double angle_at(const Point_3& p, const Point_3& q, const Point_3& r) // at p
  {
    return CGAL::to_double(CGAL::approximate_angle(q, p, r));
  }
  // The cosine of the angle at p as CGAL::approximate_angle computes it (1, the angle 0, for a zero side).
  static double cosine_at(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    const Vector_3 u = q - p, v = r - p;
    const double product = std::sqrt(CGAL::to_double(u * u) * CGAL::to_double(v * v));
    if(product == 0)
      return 1;
    return (std::max)(-1.0, (std::min)(1.0, CGAL::to_double(u * v) / product));
  }
  // The smallest angle: the arc cosine of the largest cosine, the same value as the least
  // of the three angle_at(), with one arc cosine instead of three (the passes ask for it
  // for every edge and vertex, ten rounds over).
  static double min_angle(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    return std::acos((std::max)({cosine_at(p, q, r), cosine_at(q, r, p), cosine_at(r, p, q)})) * 180. / CGAL_PI;
  }
  static Vector_3 unit_normal(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    const Vector_3 n = CGAL::cross_product(q - p, r - p);
    const double l = std::sqrt(CGAL::to_double(n.squared_length()));
    return l > 0 ? n / l : Vector_3(0, 0, 0);
  }
  static bool close_normals(const Vector_3& a, const Vector_3& b) { return CGAL::to_double(a * b) > 0.7; }

  std::array<Point_3, 3> points(face_descriptor f) const
  {
    const auto h = mesh_.halfedge(f);
    return {{mesh_.point(mesh_.source(h)), mesh_.point(mesh_.target(h)), mesh_.point(mesh_.target(mesh_.next(h)))}};
  }

  std::size_t flip_pass()
  {
    std::size_t flips = 0;
    for(auto e : mesh_.edges()) {
      if(is_feature_[std::size_t(e)])
        continue;
      const halfedge_descriptor h = mesh_.halfedge(e), o = mesh_.opposite(h);
      const vertex_descriptor a = mesh_.source(h), b = mesh_.target(h);
      const vertex_descriptor c = mesh_.target(mesh_.next(h)), d = mesh_.target(mesh_.next(o));
      if(c == d || mesh_.halfedge(c, d) != Mesh::null_halfedge() || mesh_.degree(a) <= 3 || mesh_.degree(b) <= 3)
        continue;
      const Point_3 &pa = mesh_.point(a), &pb = mesh_.point(b), &pc = mesh_.point(c), &pd = mesh_.point(d);
      const double before = (std::min)(min_angle(pa, pb, pc), min_angle(pb, pa, pd));
      const double after = (std::min)(min_angle(pa, pd, pc), min_angle(pd, pb, pc));
      if(after <= before + 1e-9)
        continue;
      const Vector_3 n1 = unit_normal(pa, pb, pc), n2 = unit_normal(pb, pa, pd);
      const Vector_3 n3 = unit_normal(pa, pd, pc), n4 = unit_normal(pd, pb, pc);
      if(!close_normals(n1, n2) || !close_normals(n3, n1) || !close_normals(n3, n2) || !close_normals(n4, n1) ||
         !close_normals(n4, n2))
        continue;
      CGAL::Euler::flip_edge(h, mesh_);
      ++flips;
      for(vertex_descriptor u : {a, b, c, d}) // their stars changed
        unsettle(u);
    }
    return flips;
  }

  /// The point `v` would move to, on its B-rep entity; false if it stays.
  bool proposal(vertex_descriptor v, Point_3& target) const
  {
    const int dimension = out_.dimension(v), entity = out_.entity(v);
    if(dimension == 0)
      return false;
    Vector_3 sum(0, 0, 0);
    int n = 0;
    for(auto h : CGAL::halfedges_around_target(mesh_.halfedge(v), mesh_)) {
      // an edge vertex moves along its edge: only its two neighbours on the edge count
      if(dimension == 1 && !is_feature_[std::size_t(mesh_.edge(h))])
        continue;
      sum = sum + (mesh_.point(mesh_.source(h)) - CGAL::ORIGIN);
      ++n;
    }
    if(n == 0 || (dimension == 1 && n != 2))
      return false;
    const Point_3 mean = CGAL::ORIGIN + sum / n;
    target = dimension == 1 ? brep_.closest_point_on_edge(std::size_t(entity), mean)
                            : brep_.move_on_surface(std::size_t(entity), mesh_.point(v), mean);
    return true;
  }

  std::size_t smooth_pass()
  {
    std::size_t moves = 0;
    for(auto v : mesh_.vertices()) {
      // A vertex whose move was refused, with its star unchanged since, would be refused again.
      if(!unsettled_[std::size_t(v)])
        continue;
      Point_3 target;
      if(!proposal(v, target)) {
        unsettled_[std::size_t(v)] = 0;
        continue;
      }
      const Point_3 old = mesh_.point(v);
      double before = 180;
      std::vector<Vector_3> old_normals;
      for(auto f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_)) {
        const auto p = points(f);
        before = (std::min)(before, min_angle(p[0], p[1], p[2]));
        old_normals.push_back(unit_normal(p[0], p[1], p[2]));
      }
      mesh_.point(v) = target;
      double after = 180;
      bool valid = true;
      std::size_t k = 0;
      for(auto f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_)) {
        const auto p = points(f);
        after = (std::min)(after, min_angle(p[0], p[1], p[2]));
        valid = valid && close_normals(unit_normal(p[0], p[1], p[2]), old_normals[k++]);
      }
      if(valid && after > before + 1e-9) {
        ++moves;
        for(auto u : CGAL::vertices_around_target(mesh_.halfedge(v), mesh_)) // their stars changed
          unsettle(u);
      } else {
        mesh_.point(v) = old;
        unsettled_[std::size_t(v)] = 0;
      }
    }
    return moves;
  }

  void unsettle(vertex_descriptor v)
  {
    if(std::size_t(v) < unsettled_.size())
      unsettled_[std::size_t(v)] = 1;
  }

  struct Star_quality
  {
    double off_corners = 180; // smallest angle not at a B-rep vertex
    double at_corners = 180;  // smallest angle at a B-rep vertex
    bool valid = true;        // no triangle turned by more than 45 degrees
  };

  /// The angles of the triangles around `v`, and whether none of them turned
  /// by more than 45 degrees from `old_normals` (in the same order).
  Star_quality star_quality(vertex_descriptor v, const std::vector<Vector_3>& old_normals) const
  {
    Star_quality q;
    std::size_t i = 0;
    for(auto f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_)) {
      const auto h = mesh_.halfedge(f);
      const std::array<vertex_descriptor, 3> w{{mesh_.source(h), mesh_.target(h), mesh_.target(mesh_.next(h))}};
      const auto p = points(f);
      for(int k = 0; k < 3; ++k) {
        double& smallest = out_.dimension(w[k]) == 0 ? q.at_corners : q.off_corners;
        smallest = (std::min)(smallest, angle_at(p[k], p[(k + 1) % 3], p[(k + 2) % 3]));
      }
      if(!old_normals.empty())
        q.valid = q.valid && close_normals(unit_normal(p[0], p[1], p[2]), old_normals[i++]);
    }
    return q;
  }

  /// Where `v` goes when moved by `step` in direction `k` of 8 (surface: in the
  /// tangent plane, then onto its side of the surface) or 2 (edge: along it);
  /// false where that leaves the vertex's side of the surface.
  bool search_move(vertex_descriptor v, const Point_3& from, int k, double step, Point_3& to) const
  {
    const int entity = out_.entity(v);
    if(out_.dimension(v) == 1) {
      if(k >= 2)
        return false;
      const double s = brep_.arc_length_on_edge(std::size_t(entity), from) + (k == 0 ? step : -step);
      to = brep_.point_on_edge(std::size_t(entity), s);
      return to != from;
    }
    const Vector_3 n = brep_.normal(std::size_t(entity), from);
    // any unit vector of the tangent plane, then its quarter turn
    Vector_3 u = CGAL::cross_product(n, std::abs(CGAL::to_double(n.x())) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0));
    u = u / std::sqrt(CGAL::to_double(u.squared_length()));
    const Vector_3 w = CGAL::cross_product(n, u);
    const double a = k * CGAL_PI / 4;
    const Point_3 target = from + step * (std::cos(a) * u + std::sin(a) * w);
    to = brep_.move_on_surface(std::size_t(entity), from, target);
    // The closest point can lie across a wall thinner than the step (next to
    // a sharp trailing edge): there the normal turns back.
    return CGAL::to_double(brep_.normal(std::size_t(entity), to) * n) > 0.5 &&
           CGAL::to_double(CGAL::squared_distance(to, target)) < step * step;
  }

  /// Pattern search on the vertices of the triangles with an angle below 20
  /// degrees away from B-rep vertices, and on their neighbours that have an
  /// angle below 25 degrees (Mesh_3's bound) around them: a fan's vertex
  /// alone stops at the angles of the triangles next to it. Each move raises
  /// the smallest angle around the vertex away from B-rep vertices, lowers
  /// none at a B-rep vertex and keeps the triangles' normals within 45
  /// degrees.
  /// Only there: moving the vertices of triangles that are already good
  /// trades little angle for long slides along B-rep edges, after which the
  /// triangles on the two sides of an edge no longer face each other and the
  /// prisms of the two walls' stacks meet skewed (the leaned cylinder's foot:
  /// OpenFOAM skewness 5.7). An angle at a B-rep vertex is the input's, not
  /// the mesh's, and starts no search.
  std::size_t search_pass()
  {
    // the smallest angle off B-rep vertices of the triangles around each vertex
    std::vector<double> smallest(mesh_.number_of_vertices() + mesh_.number_of_removed_vertices(), 180);
    for(auto f : mesh_.faces()) {
      const auto h = mesh_.halfedge(f);
      const std::array<vertex_descriptor, 3> v{{mesh_.source(h), mesh_.target(h), mesh_.target(mesh_.next(h))}};
      const auto p = points(f); // in the same order
      double angle = 180;
      for(int k = 0; k < 3; ++k)
        if(out_.dimension(v[k]) != 0)
          angle = (std::min)(angle, angle_at(p[k], p[(k + 1) % 3], p[(k + 2) % 3]));
      for(int k = 0; k < 3; ++k)
        smallest[std::size_t(v[k])] = (std::min)(smallest[std::size_t(v[k])], angle);
    }
    std::vector<vertex_descriptor> candidates;
    for(auto v : mesh_.vertices())
      if(out_.dimension(v) != 0 && smallest[std::size_t(v)] < 20) {
        candidates.push_back(v);
        for(auto w : CGAL::vertices_around_target(mesh_.halfedge(v), mesh_))
          if(out_.dimension(w) != 0 && smallest[std::size_t(w)] < 25)
            candidates.push_back(w);
      }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::size_t moves = 0;
    for(vertex_descriptor v : candidates) {
      std::vector<Vector_3> old_normals;
      double shortest = std::numeric_limits<double>::infinity();
      for(auto f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_)) {
        const auto p = points(f);
        old_normals.push_back(unit_normal(p[0], p[1], p[2]));
      }
      for(auto h : CGAL::halfedges_around_target(mesh_.halfedge(v), mesh_))
        shortest = (std::min)(shortest, std::sqrt(CGAL::to_double(
                                          CGAL::squared_distance(mesh_.point(mesh_.source(h)), mesh_.point(v)))));
      const Point_3 start = mesh_.point(v);
      // The angles off B-rep vertices are raised; those at B-rep vertices are
      // the input's and must only not get smaller (trading the mesh's angles
      // for a corner's made the half nacelle's worse).
      const Star_quality initial = star_quality(v, {});
      double best = initial.off_corners;
      bool moved = false;
      for(double step = 0.25 * shortest; step > 0.005 * shortest; step /= 2) {
        bool improved = true;
        while(improved) {
          improved = false;
          const Point_3 from = mesh_.point(v);
          for(int k = 0; k < 8; ++k) {
            Point_3 to;
            if(!search_move(v, from, k, step, to))
              continue;
            mesh_.point(v) = to;
            const Star_quality q = star_quality(v, old_normals);
            if(q.valid && q.off_corners > best + 1e-6 && q.at_corners >= initial.at_corners) {
              best = q.off_corners;
              improved = moved = true;
              break;
            }
            mesh_.point(v) = from;
          }
        }
      }
      if(moved && mesh_.point(v) != start)
        ++moves;
    }
    return moves;
  }

  const Brep<K>& brep_;
  Classified_surface_mesh<K>& out_;
  Mesh& mesh_;
  std::vector<bool> is_feature_; // flips create no feature and keep edge indices: computed once
  // 0 for a vertex whose smoothing move was refused and whose star has not changed since
  std::vector<char> unsettled_;
};

/// Improves the smallest angles of `out` (see the file comment), at most `rounds` rounds.
template <class K>
void improve_surface_mesh(const Brep<K>& brep, Classified_surface_mesh<K>& out, unsigned int rounds)
{
  Surface_mesh_improver<K> improver(brep, out);
  improver.run(rounds);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_IMPROVE_SURFACE_MESH_H
