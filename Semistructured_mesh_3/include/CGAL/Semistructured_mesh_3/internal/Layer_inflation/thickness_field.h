// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The automatic thickness field (beyond the paper, its future work): thin the
// stack where the normals converge (the top face would shrink or fold: a
// concave corner) and where the gap in front of the wall is small, then
// limit how fast the thickness changes from node to node, so that fewer
// prisms have to be removed later.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_THICKNESS_FIELD_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_THICKNESS_FIELD_H

#include <CGAL/Semistructured_mesh_3/Layer_stack.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <queue>
#include <set>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

struct Thickness_settings
{
  /// Each layer's triangle keeps at least this fraction of its area and of its height along the normals.
  double min_layer_face_ratio = 0.3;
  /// The stack fills at most this fraction of the free distance along the normal.
  double gap_fraction = Layer_defaults::gap_fraction;
  /// The thickness changes by at most this much per unit of distance between neighbours.
  double max_thickness_gradient = 0.2;
  /// A column with an invalid prism is thinned by this factor per round, at most this many rounds.
  double thinning_factor = 0.7;
  int max_thinning_rounds = 12;
};

/// Largest t in (0, 1] with a + b s + c s^2 >= 0 for all s in [0, t], given a > 0:
/// the smallest positive root, if below 1.
inline double first_root_in_unit_interval(double a, double b, double c)
{
  double root = 2;
  if(c == 0) {
    if(b < 0)
      root = -a / b;
  } else {
    const double discriminant = b * b - 4 * a * c;
    if(discriminant >= 0) {
      const double s = std::sqrt(discriminant);
      for(double r : {(-b - s) / (2 * c), (-b + s) / (2 * c)})
        if(r > 0)
          root = (std::min)(root, r);
    }
  }
  return (std::min)(1.0, root);
}

/// Convergence limit: the factor in (0, 1] of each node's thickness such that
/// over every face, the triangle of every layer keeps at least
/// `min_ratio` of its area (measured along the wall face's normal, so a fold
/// counts negative) and of its height seen along each node's normal (so the
/// column of a node never crosses the triangle of the layer below).
template <class K>
void limit_by_face_shrinking(const std::vector<typename K::Point_3>& points,
                             const std::vector<typename K::Vector_3>& normals,
                             const std::vector<std::array<std::size_t, 3>>& faces, double min_ratio,
                             std::vector<double>& thickness)
{
  using Vector_3 = typename K::Vector_3;
  for(int pass = 0; pass < 3; ++pass) { // the limits interact through shared nodes
    for(const auto& f : faces) {
      const Vector_3 d0 = normals[f[0]] * thickness[f[0]], d1 = normals[f[1]] * thickness[f[1]],
                     d2 = normals[f[2]] * thickness[f[2]];
      const Vector_3 B = points[f[1]] - points[f[0]], C = points[f[2]] - points[f[0]];
      const Vector_3 DB = d1 - d0, DC = d2 - d0;
      // the area vector of the triangle at a fraction t of the thickness: A0 + t A1 + t^2 A2
      const Vector_3 A0 = CGAL::cross_product(B, C);
      const Vector_3 A1 = CGAL::cross_product(DB, C) + CGAL::cross_product(B, DC);
      const Vector_3 A2 = CGAL::cross_product(DB, DC);
      double t = 1;
      const auto limit_along = [&](const Vector_3& u) {
        const double f0 = CGAL::to_double(A0 * u);
        if(f0 > 0)
          t = (std::min)(t, first_root_in_unit_interval((1 - min_ratio) * f0, CGAL::to_double(A1 * u),
                                                        CGAL::to_double(A2 * u)));
      };
      limit_along(A0);
      for(std::size_t v : f)
        limit_along(-normals[v]); // the face is oriented out of the domain, the normals into it
      if(t < 1)
        for(std::size_t v : f)
          thickness[v] *= t;
    }
  }
}

/// Gap limit: the distance along each node's normal to the surface, faces
/// around the node and faces of the patches it slides on left out.
template <class K, class Mesh, class SkipFaces>
void limit_by_gap(const Mesh& mesh, const std::vector<std::size_t>& surface_vertex_of_node,
                  const std::vector<typename K::Vector_3>& normals, double gap_fraction, const SkipFaces& skip_faces,
                  std::vector<double>& thickness)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  using Ray_3 = typename K::Ray_3;
  using face_descriptor = typename Mesh::Face_index;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  for(std::size_t i = 0; i < surface_vertex_of_node.size(); ++i) {
    const auto v = typename Mesh::Vertex_index(typename Mesh::size_type(surface_vertex_of_node[i]));
    const auto& p = mesh.point(v);
    const Ray_3 ray(p, normals[i]);
    std::function<bool(face_descriptor)> skip = [&](face_descriptor f) { return skip_faces(i, f); };
    const auto hit = tree.first_intersection(ray, skip);
    if(!hit)
      continue;
    double distance = 0;
    if(const auto* q = boost::get<typename K::Point_3>(&hit->first))
      distance = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, *q)));
    else if(const auto* s = boost::get<typename K::Segment_3>(&hit->first))
      distance = std::sqrt(CGAL::to_double((std::min)(CGAL::squared_distance(p, s->source()),
                                                      CGAL::squared_distance(p, s->target()))));
    thickness[i] = (std::min)(thickness[i], gap_fraction * distance);
  }
}

/// Gradient limit: thickness[i] <= thickness[j] + gradient * |p_i p_j| for
/// neighbours, by a Dijkstra sweep from the thinnest node (deterministic).
template <class K>
void limit_gradient(const std::vector<typename K::Point_3>& points,
                    const std::vector<std::vector<std::size_t>>& neighbors, double gradient,
                    std::vector<double>& thickness)
{
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for(std::size_t i = 0; i < thickness.size(); ++i)
    queue.emplace(thickness[i], i);
  while(!queue.empty()) {
    const auto [t, i] = queue.top();
    queue.pop();
    if(t > thickness[i])
      continue; // stale entry
    for(std::size_t j : neighbors[i]) {
      const double limit = t + gradient * std::sqrt(CGAL::to_double(CGAL::squared_distance(points[i], points[j])));
      if(limit < thickness[j]) {
        thickness[j] = limit;
        queue.emplace(limit, j);
      }
    }
  }
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_THICKNESS_FIELD_H
