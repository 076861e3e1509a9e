// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Last resort for a pocket the front loop could not close: if the pocket is
// star-shaped, one interior point sees all its faces and the tetrahedra from
// that point fill it, keeping its boundary (this is how a Schoenhardt prism,
// which has no tetrahedralisation on its own vertices, gets closed).
//
// The point is the deepest point of the pocket's kernel (`Kernel_point`).
// Nothing is trusted from that construction: each tetrahedron goes through the
// same exact validation as in the front loop, and if one fails all of them
// are taken back, leaving the front as it was.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_POCKET_FILL_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_POCKET_FILL_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Candidate_validation.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Kernel_point.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The edge-connected components of the live front, each a closed surface. With
/// `through_manifold_edges_only`, faces are joined only across edges with exactly two
/// front faces: two pockets that touch along an edge then come out separately.
template <class GT>
std::vector<std::vector<Face_id>> front_components(const Fill_state<GT>& s, bool through_manifold_edges_only)
{
  std::vector<Face_id> faces;
  s.front.for_each_face([&](Face_id f) { faces.push_back(f); });
  std::vector<std::size_t> parent(faces.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t i) {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::pair<std::pair<Local_vertex, Local_vertex>, std::size_t>> edges;
  edges.reserve(3 * faces.size());
  for(std::size_t i = 0; i < faces.size(); ++i) {
    const auto& v = s.front.face(faces[i]).v;
    for(int k = 0; k < 3; ++k)
      edges.push_back({std::minmax(v[std::size_t(k)], v[std::size_t((k + 1) % 3)]), i});
  }
  std::sort(edges.begin(), edges.end());
  for(std::size_t k = 0; k < edges.size();) {
    std::size_t end = k + 1;
    while(end < edges.size() && edges[end].first == edges[k].first)
      ++end;
    if(!through_manifold_edges_only || end - k == 2)
      for(std::size_t j = k + 1; j < end; ++j)
        parent[find(edges[j].second)] = find(edges[k].second);
    k = end;
  }
  std::vector<std::vector<Face_id>> components;
  std::vector<std::size_t> index(faces.size(), std::size_t(-1));
  for(std::size_t i = 0; i < faces.size(); ++i) {
    const std::size_t root = find(i);
    if(index[root] == std::size_t(-1)) {
      index[root] = components.size();
      components.emplace_back();
    }
    components[index[root]].push_back(faces[i]);
  }
  return components;
}

/// The deepest point of the kernel of the pocket bounded by `triangles` (see Kernel_point.h);
/// with a negative depth if the pocket is not star-shaped (then the point that sees all
/// faces best).
template <class GT>
Kernel_point pocket_kernel_point(const Fill_state<GT>& s, const std::vector<std::array<Local_vertex, 3>>& triangles)
{
  Vector_3d centre;
  for(const auto& v : triangles)
    centre = centre + Vector_3d::from_point(s.points[v[0]]);
  centre = centre * (1.0 / double(triangles.size()));
  std::vector<Vector_3d> normals;
  std::vector<double> offsets;
  for(const auto& v : triangles) {
    const Vector_3d a = Vector_3d::from_point(s.points[v[0]]) - centre, b = Vector_3d::from_point(s.points[v[1]]) - centre,
                  c = Vector_3d::from_point(s.points[v[2]]) - centre;
    Vector_3d n = (b - a).cross(c - a);
    const double length = n.length();
    if(!(length > 0))
      return Kernel_point();
    n = n * (1.0 / length);
    normals.push_back(n);
    offsets.push_back(n.dot(a));
  }
  Kernel_point kernel = deepest_kernel_point(normals, offsets);
  kernel.point = kernel.point + centre;
  return kernel;
}

/// Closes the pocket bounded by `pocket` (live front faces) from one interior point.
/// Returns false, with the front unchanged, if no such point works.
template <class GT>
bool fill_pocket_from_star_point(Fill_state<GT>& s, const std::vector<Face_id>& pocket)
{
  using Point_3 = typename GT::Point_3;
  if(pocket.size() < 4)
    return false;
  std::vector<std::array<Local_vertex, 3>> triangles;
  for(Face_id f : pocket) {
    if(!s.front.face(f).alive)
      return false;
    triangles.push_back(s.front.face(f).v);
  }
  const Kernel_point kernel = pocket_kernel_point(s, triangles);
  if(!kernel.found || !(kernel.depth > 0))
    return false;
  const Vector_3d x = kernel.point;
  const Point_3 star(x.x, x.y, x.z);
  for(const auto& v : triangles)
    if(CGAL::orientation(s.points[v[0]], s.points[v[1]], s.points[v[2]], star) != CGAL::NEGATIVE)
      return false;

  const Local_vertex apex = s.add_vertex(star);
  std::vector<Tetrahedron_id> added;
  bool ok = true;
  for(const auto& v : triangles) {
    const Face_id f = s.front.find_oriented(v[0], v[1], v[2]);
    Nearby_faces nearby; // empty box: the validation queries the front itself
    Face_id blocker;
    if(f == no_face || !Candidate_validation<GT>::is_valid(s, f, apex, star, nearby, blocker)) {
      ok = false;
      break;
    }
    added.push_back(s.add_tetrahedron({{v[0], v[2], v[1], apex}}));
  }
  if(!ok) {
    for(auto it = added.rbegin(); it != added.rend(); ++it)
      s.remove_tetrahedron(*it);
    return false;
  }
  return true;
}

/// Closes a pocket that is not star-shaped by a greedy front inside it: at each step,
/// over every face of the pocket and every candidate apex (every vertex of the pocket,
/// and new points above the face at decreasing heights, down to very close to it), the
/// valid tetrahedron of best quality is built. A new point close enough to a face
/// always gives a valid tetrahedron, so the search rarely runs dry; it is bounded by
/// `max_steps` all the same. Returns false, with the front unchanged, if the pocket
/// did not close.
template <class GT>
bool fill_pocket_exhaustively(Fill_state<GT>& s, const std::vector<Face_id>& pocket, std::size_t max_steps)
{
  using Point_3 = typename GT::Point_3;
  std::vector<char> in_pocket(s.points.size(), 0);
  std::vector<Local_vertex> vertices;
  for(Face_id f : pocket) {
    if(!s.front.face(f).alive)
      return false;
    for(Local_vertex u : s.front.face(f).v)
      if(!in_pocket[u]) {
        in_pocket[u] = 1;
        vertices.push_back(u);
      }
  }
  // The point that sees the pocket's faces best (it is star-shaped from it, or nearly):
  // offered as an apex to every face, so a pocket that is almost star-shaped closes
  // mostly around it.
  std::vector<std::array<Local_vertex, 3>> triangles;
  for(Face_id f : pocket)
    triangles.push_back(s.front.face(f).v);
  const Kernel_point kernel = pocket_kernel_point(s, triangles);
  bool kernel_used = !kernel.found;
  std::vector<Tetrahedron_id> added;
  // The pocket's faces: every live face on pocket vertices only, in increasing id. Found
  // once on the whole front; after that a step changes only the faces of its tetrahedron
  // (all on pocket vertices), so the list is kept up to date from them. A scan of the
  // whole front at every step made the closure quadratic on large fills.
  std::vector<Face_id> faces;
  s.front.for_each_face([&](Face_id f) {
    const auto& v = s.front.face(f).v;
    if(in_pocket[v[0]] && in_pocket[v[1]] && in_pocket[v[2]])
      faces.push_back(f);
  });
  for(std::size_t step = 0; step < max_steps; ++step) {
    if(faces.empty())
      return true;
    double best_quality = -1;
    Face_id best_face = no_face;
    Local_vertex best_vertex = 0;
    Point_3 best_point;
    bool best_is_new = false;
    for(Face_id f : faces) {
      const auto& v = s.front.face(f).v;
      const Point_3 &pa = s.points[v[0]], &pb = s.points[v[1]], &pc = s.points[v[2]];
      const Vector_3d a = Vector_3d::from_point(pa), b = Vector_3d::from_point(pb), c = Vector_3d::from_point(pc);
      struct Option
      {
        double quality;
        bool is_new;
        Local_vertex vertex;
        Vector_3d point;
      };
      std::vector<Option> options;
      // An existing vertex scores one point per front face its tetrahedron closes besides
      // the base, on top of its quality: shrinking the pocket comes first.
      for(Local_vertex u : vertices)
        if(u != v[0] && u != v[1] && u != v[2] && CGAL::orientation(pa, pb, pc, s.points[u]) == CGAL::NEGATIVE) {
          const double q = mean_ratio(a, c, b, Vector_3d::from_point(s.points[u]));
          if(!(q > numerically_flat_quality))
            continue;
          const int closes = int(s.front.find_oriented(v[0], v[2], u) != no_face) +
                             int(s.front.find_oriented(v[2], v[1], u) != no_face) +
                             int(s.front.find_oriented(v[0], u, v[1]) != no_face);
          options.push_back(Option{q + closes, false, u, Vector_3d()});
        }
      const Vector_3d normal = (b - a).cross(c - a);
      const double length = normal.length();
      const double edge = ((b - a).length() + (c - b).length() + (a - c).length()) / 3.0;
      if(!kernel_used) {
        const double q = mean_ratio(a, c, b, kernel.point);
        if(q > 0)
          options.push_back(Option{0.9 * q + 0.5, true, 0, kernel.point});
      }
      if(length > 0)
        for(double height : {0.8, 0.5, 0.3, 0.15, 0.06, 0.02}) {
          const Vector_3d p = (a + b + c) * (1.0 / 3.0) + normal * (-height * edge / length);
          // Scaled down: a new point is worth less than an existing vertex of the same quality.
          const double q = mean_ratio(a, c, b, p);
          if(q > 0)
            options.push_back(Option{0.7 * q, true, 0, p});
        }
      std::stable_sort(options.begin(), options.end(),
                       [](const Option& x, const Option& y) { return x.quality > y.quality; });
      for(const Option& o : options) {
        if(!(o.quality > best_quality))
          break;
        const Point_3 apex_point = o.is_new ? Point_3(o.point.x, o.point.y, o.point.z) : s.points[o.vertex];
        const Local_vertex apex = o.is_new ? Local_vertex(s.points.size()) : o.vertex;
        Nearby_faces nearby;
        Face_id blocker;
        if(Candidate_validation<GT>::is_valid(s, f, apex, apex_point, nearby, blocker)) {
          best_quality = o.quality;
          best_face = f;
          best_is_new = o.is_new;
          best_vertex = o.vertex;
          best_point = apex_point;
          break;
        }
      }
    }
    if(best_face == no_face) {
      break;
    }
    const auto v = s.front.face(best_face).v;
    Local_vertex apex = best_vertex;
    if(best_is_new) {
      apex = s.add_vertex(best_point);
      in_pocket.push_back(1);
      vertices.push_back(apex);
      if(!kernel_used && Vector_3d::from_point(best_point).x == kernel.point.x && Vector_3d::from_point(best_point).y == kernel.point.y &&
         Vector_3d::from_point(best_point).z == kernel.point.z)
        kernel_used = true;
    }
    const std::array<Local_vertex, 4> tetrahedron{{v[0], v[2], v[1], apex}};
    added.push_back(s.add_tetrahedron(tetrahedron));
    // The faces that closed are dead now (a dead id may have been reused by a new face:
    // it comes back below); the faces of the tetrahedron that did not close are new.
    faces.erase(std::remove_if(faces.begin(), faces.end(), [&](Face_id f) { return !s.front.face(f).alive; }),
                faces.end());
    for(const auto& k : Tetrahedron_store::face) {
      const Face_id g = s.front.find_oriented(tetrahedron[std::size_t(k[0])], tetrahedron[std::size_t(k[2])],
                                              tetrahedron[std::size_t(k[1])]);
      if(g != no_face)
        faces.push_back(g);
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  }
  for(auto it = added.rbegin(); it != added.rend(); ++it)
    s.remove_tetrahedron(*it);
  return false;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_POCKET_FILL_H
