// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tests of one layer cell on its own: validity, decided exactly as
// check_mesh() decides it (every tetrahedron of every admissible split
// positive), and the quality bounds, measured in doubles (they are bounds
// on shape, not yes/no geometric facts): the twist of a prism (angle between
// its bottom and top normals), its skew (largest angle between a vertical
// edge and the bottom normal), its aspect ratio (longest edge over shortest)
// and the least dihedral angle of the tetrahedra of its admissible splits.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_CELL_TESTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_CELL_TESTS_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Cell_splits.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/classify_cell.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

/// The quality bounds a layer cell must meet (angles in degrees).
struct Quality_bounds
{
  double max_twist_angle = 60;
  double max_skew_angle = 80;
  double max_aspect_ratio = 1e5;
  double min_split_dihedral_angle = 0;
};

/// The shape figures of one cell; twist, skew and aspect ratio are 0 for a pyramid or a tetrahedron.
struct Cell_measures
{
  double twist_angle = 0;
  double skew_angle = 0;
  double aspect_ratio = 0;
  double min_split_dihedral_angle = 180;
};

/// Calls `f(Cell_splits<N>)` and gives the cell's points as an array of N pointers.
template <class Point, class F>
void with_cell_points(const Layer_cell& cell, const std::vector<Point>& points, F&& f)
{
  auto call = [&](auto n) {
    constexpr int N = decltype(n)::value;
    std::array<const Point*, N> p;
    for(int k = 0; k < N; ++k)
      p[std::size_t(k)] = &points[cell.vertices[std::size_t(k)]];
    f(p);
  };
  if(cell.size == 4)
    call(std::integral_constant<int, 4>());
  else if(cell.size == 5)
    call(std::integral_constant<int, 5>());
  else
    call(std::integral_constant<int, 6>());
}

/// Exact: every tetrahedron of every admissible split is positive.
template <class K>
bool is_valid_cell(const Layer_cell& cell, const std::vector<typename K::Point_3>& points)
{
  bool valid = false;
  with_cell_points(cell, points, [&](const auto& p) {
    constexpr int N = int(std::tuple_size<std::decay_t<decltype(p)>>::value);
    valid = classify_cell<N, K>(p, K()).validity == Cell_validity::valid;
  });
  return valid;
}

// The angle between two directions of a cell, the worst (180) where one is zero.
inline double angle_between(const Vector_3d& a, const Vector_3d& b) { return approximate_angle(a, b, 180); }

/// The shape figures of `cell`; the least dihedral angle of its splits only `with_split_dihedral_angle`
/// (else it stays 180: the checks need it only where a bound on it is set).
template <class K>
Cell_measures measure_cell(const Layer_cell& cell, const std::vector<typename K::Point_3>& points,
                           bool with_split_dihedral_angle = true)
{
  Cell_measures m;
  std::array<Vector_3d, 6> p;
  for(int k = 0; k < cell.size; ++k)
    p[std::size_t(k)] = Vector_3d::from_point(points[cell.vertices[std::size_t(k)]]);
  if(with_split_dihedral_angle)
    with_cell_points(cell, points, [&](const auto& pointers) {
      constexpr int N = int(std::tuple_size<std::decay_t<decltype(pointers)>>::value);
      using Splits = Cell_splits<N>;
      static const int edge[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};
      // the least angle is that of the largest cosine (computed as approximate_angle() computes it): one
      // arc cosine per cell, not one per dihedral angle
      double largest_cosine = -2;
      for(int t = 0; t < Splits::number_of_tetrahedra; ++t) {
        const int* v = Splits::tetrahedron[t];
        for(const auto& e : edge) {
          const Vector_3d& a = p[std::size_t(v[e[0]])];
          const Vector_3d axis = p[std::size_t(v[e[1]])] - a;
          const Vector_3d u = axis.cross(p[std::size_t(v[e[2]])] - a), w = axis.cross(p[std::size_t(v[e[3]])] - a);
          if(!(u.squared_length() > 0) || !(w.squared_length() > 0))
            continue; // the worst angle (180): not the least
          const double product = std::sqrt(u.squared_length() * w.squared_length());
          if(product == 0) {
            largest_cosine = 1; // approximate_angle() takes an underflow for 0 degrees
            continue;
          }
          largest_cosine = (std::max)(largest_cosine, (std::min)(1.0, (std::max)(-1.0, u.dot(w) / product)));
        }
      }
      if(largest_cosine > -2)
        m.min_split_dihedral_angle = std::acos(largest_cosine) * 180. / CGAL_PI;
    });
  if(cell.size != 6)
    return m;
  const Vector_3d bottom_normal = (p[1] - p[0]).cross(p[2] - p[0]);
  const Vector_3d top_normal = (p[4] - p[3]).cross(p[5] - p[3]);
  m.twist_angle = angle_between(bottom_normal, top_normal);
  double shortest = -1, longest = 0;
  static const int prism_edge[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}};
  for(const auto& e : prism_edge) {
    const Vector_3d d = p[std::size_t(e[1])] - p[std::size_t(e[0])];
    const double length = std::sqrt(d.dot(d));
    shortest = shortest < 0 ? length : (std::min)(shortest, length);
    longest = (std::max)(longest, length);
  }
  m.aspect_ratio = shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity();
  for(int i = 0; i < 3; ++i)
    m.skew_angle = (std::max)(m.skew_angle, angle_between(p[std::size_t(i + 3)] - p[std::size_t(i)], bottom_normal));
  return m;
}

inline bool meets_bounds(const Cell_measures& m, const Quality_bounds& b)
{
  return m.twist_angle <= b.max_twist_angle && m.skew_angle <= b.max_skew_angle &&
         m.aspect_ratio <= b.max_aspect_ratio && m.min_split_dihedral_angle >= b.min_split_dihedral_angle;
}

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_CELL_TESTS_H
