// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A certified floating-point filter for "these two point sets are separated
// by a plane": project both sets on a direction and compare the ranges,
// each dot product widened by a rigorous bound on its rounding error. Like
// the static filters of CGAL's kernels, it only ever answers "separated" when
// that is certain; when it cannot tell, the caller falls back to exact
// predicates. Any direction is sound (it need not be computed exactly), so
// the directions are face normals computed in doubles.
//
// The bound: for doubles n and p, the computed s = fl(n.p) (3 products, 2
// sums, round-to-nearest) satisfies |s - n.p| <= gamma_3 e with
// e = |n_x p_x| + |n_y p_y| + |n_z p_z| and gamma_3 = 3u/(1-3u) < 3.4e-16,
// u = 2^-53, barring underflow. We widen by 1e-15 e, which also covers the
// rounding of e and of the widening itself, plus 1e-290 against underflow.
// An overflow gives an infinite e, hence NaN bounds, and a NaN comparison
// answers "not separated".

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CERTIFIED_SEPARATION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CERTIFIED_SEPARATION_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// An interval that certainly contains the projections n.p of the points.
struct Certified_range
{
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
};

inline Certified_range certified_projection(const Vector_3d& n, const Vector_3d* points, int number)
{
  Certified_range range;
  for(int i = 0; i < number; ++i) {
    const Vector_3d& p = points[i];
    const double s = n.x * p.x + n.y * p.y + n.z * p.z;
    const double e = std::abs(n.x * p.x) + std::abs(n.y * p.y) + std::abs(n.z * p.z);
    const double margin = 1e-15 * e + 1e-290;
    const double low = s - margin, high = s + margin;
    // written so that a NaN bound poisons the range
    range.low = (low < range.low || low != low) ? low : range.low;
    range.high = (high > range.high || high != high) ? high : range.high;
  }
  return range;
}

/// True only if the projections of `a` and `b` on `n` are certainly disjoint,
/// i.e. a plane normal to `n` strictly separates the two point sets (and so
/// their convex hulls).
inline bool certainly_separated_along(const Vector_3d& n, const Vector_3d* a, int number_a, const Vector_3d* b,
                                      int number_b)
{
  const Certified_range ra = certified_projection(n, a, number_a);
  const Certified_range rb = certified_projection(n, b, number_b);
  return ra.high < rb.low || rb.high < ra.low;
}

/// True only if every point of `b` lies certainly beyond every point of `a`
/// along `n` (for `n` an outward normal of a face of `a`: beyond that face's
/// plane). Stops at the first point of `b` that is not.
inline bool certainly_beyond_along(const Vector_3d& n, const Vector_3d* a, int number_a, const Vector_3d* b,
                                   int number_b)
{
  double a_high = -std::numeric_limits<double>::infinity();
  for(int i = 0; i < number_a; ++i) {
    const Vector_3d& p = a[i];
    const double s = n.x * p.x + n.y * p.y + n.z * p.z;
    const double e = std::abs(n.x * p.x) + std::abs(n.y * p.y) + std::abs(n.z * p.z);
    const double high = s + (1e-15 * e + 1e-290);
    if(!(high <= a_high))
      a_high = high; // also takes a NaN, which then fails every comparison below
  }
  for(int i = 0; i < number_b; ++i) {
    const Vector_3d& p = b[i];
    const double s = n.x * p.x + n.y * p.y + n.z * p.z;
    const double e = std::abs(n.x * p.x) + std::abs(n.y * p.y) + std::abs(n.z * p.z);
    if(!(s - (1e-15 * e + 1e-290) > a_high))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CERTIFIED_SEPARATION_H
