// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The deepest point of the kernel of a closed polyhedral pocket: the point x
// maximising t subject to n_i . x + t <= b_i for every face plane (unit
// normals n_i pointing out of the pocket). If t > 0 the pocket is star-shaped
// from x, and the cones from x over its faces fill it.
//
// Solved through its dual, min b . lambda s.t. sum lambda_i (n_i, 1) = (0,0,0,1),
// lambda >= 0: four equality rows, so a small dense two-phase simplex (Bland's
// rule, no cycling) is enough; x and t are the simplex multipliers of the final
// basis. This is a construction in doubles: the caller decides with exact
// orientations whether the point it returns really sees every face.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_KERNEL_POINT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_KERNEL_POINT_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

struct Kernel_point
{
  bool found = false; // the LP was solved
  Vector_3d point;
  double depth = 0; // t: the distance from `point` to the nearest face plane (negative: empty kernel)
};

/// `normals[i]` (unit, outward) and `offsets[i]` = normals[i] . (a point of face i).
inline Kernel_point deepest_kernel_point(const std::vector<Vector_3d>& normals, const std::vector<double>& offsets)
{
  Kernel_point result;
  const int m = int(normals.size());
  if(m < 4)
    return result;
  const int rows = 4, columns = m + 4; // m face columns, then 4 artificial ones
  const double tolerance = 1e-12;
  std::vector<double> tableau(std::size_t(rows * (columns + 1)), 0.0);
  auto at = [&](int r, int c) -> double& { return tableau[std::size_t(r * (columns + 1) + c)]; };
  for(int i = 0; i < m; ++i) {
    at(0, i) = normals[std::size_t(i)].x;
    at(1, i) = normals[std::size_t(i)].y;
    at(2, i) = normals[std::size_t(i)].z;
    at(3, i) = 1.0;
  }
  for(int r = 0; r < rows; ++r)
    at(r, m + r) = 1.0;
  at(3, columns) = 1.0;
  std::array<int, 4> basis{{m, m + 1, m + 2, m + 3}};

  auto pivot = [&](int pr, int pc) {
    const double p = at(pr, pc);
    for(int c = 0; c <= columns; ++c)
      at(pr, c) /= p;
    for(int r = 0; r < rows; ++r)
      if(r != pr && at(r, pc) != 0.0) {
        const double f = at(r, pc);
        for(int c = 0; c <= columns; ++c)
          at(r, c) -= f * at(pr, c);
      }
    basis[std::size_t(pr)] = pc;
  };

  // Minimises cost over the columns allowed to enter; false if unbounded or too long.
  auto simplex = [&](const std::vector<double>& cost, int allowed_columns) {
    for(int iteration = 0; iteration < 50 * (columns + 10); ++iteration) {
      int entering = -1;
      for(int c = 0; c < allowed_columns && entering < 0; ++c) {
        double reduced = cost[std::size_t(c)];
        for(int r = 0; r < rows; ++r)
          reduced -= cost[std::size_t(basis[std::size_t(r)])] * at(r, c);
        if(reduced < -tolerance)
          entering = c;
      }
      if(entering < 0)
        return true;
      int leaving = -1;
      double best = 0;
      for(int r = 0; r < rows; ++r)
        if(at(r, entering) > tolerance) {
          const double ratio = at(r, columns) / at(r, entering);
          if(leaving < 0 || ratio < best - tolerance ||
             (ratio <= best + tolerance && basis[std::size_t(r)] < basis[std::size_t(leaving)])) {
            leaving = r;
            best = ratio;
          }
        }
      if(leaving < 0)
        return false;
      pivot(leaving, entering);
    }
    return false;
  };

  std::vector<double> phase_one(std::size_t(columns), 0.0);
  for(int r = 0; r < rows; ++r)
    phase_one[std::size_t(m + r)] = 1.0;
  if(!simplex(phase_one, columns))
    return result;
  // Drive the artificial columns out of the basis (the rows have full rank for a closed pocket).
  for(int r = 0; r < rows; ++r)
    if(basis[std::size_t(r)] >= m) {
      int best = -1;
      for(int c = 0; c < m; ++c)
        if(std::abs(at(r, c)) > 1e-9 && (best < 0 || std::abs(at(r, c)) > std::abs(at(r, best))))
          best = c;
      if(best < 0)
        return result;
      pivot(r, best);
    }
  std::vector<double> phase_two(std::size_t(columns), 0.0);
  for(int i = 0; i < m; ++i)
    phase_two[std::size_t(i)] = offsets[std::size_t(i)];
  if(!simplex(phase_two, m))
    return result;

  // Multipliers w: B^T w = cost of the basis, with B the basic columns (n_i, 1).
  double a[4][5];
  for(int r = 0; r < rows; ++r) {
    const int i = basis[std::size_t(r)];
    a[r][0] = normals[std::size_t(i)].x;
    a[r][1] = normals[std::size_t(i)].y;
    a[r][2] = normals[std::size_t(i)].z;
    a[r][3] = 1.0;
    a[r][4] = offsets[std::size_t(i)];
  }
  for(int c = 0; c < 4; ++c) {
    int p = c;
    for(int r = c + 1; r < 4; ++r)
      if(std::abs(a[r][c]) > std::abs(a[p][c]))
        p = r;
    if(!(std::abs(a[p][c]) > 1e-14))
      return result;
    for(int k = 0; k < 5; ++k)
      std::swap(a[c][k], a[p][k]);
    for(int r = 0; r < 4; ++r)
      if(r != c) {
        const double f = a[r][c] / a[c][c];
        for(int k = c; k < 5; ++k)
          a[r][k] -= f * a[c][k];
      }
  }
  result.point = Vector_3d(a[0][4] / a[0][0], a[1][4] / a[1][1], a[2][4] / a[2][2]);
  result.depth = a[3][4] / a[3][3];
  result.found = std::isfinite(result.point.x) && std::isfinite(result.point.y) && std::isfinite(result.point.z);
  return result;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_KERNEL_POINT_H
