// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's one vector of doubles, for measures that rank, size and
// report (shape, sizing, face skewness): never for a yes/no geometric
// decision, which goes through the kernel's exact predicates.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_VECTOR_3D_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_VECTOR_3D_H

#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

struct Vector_3d
{
  double x = 0, y = 0, z = 0;

  Vector_3d() = default;
  Vector_3d(double a, double b, double c) : x(a), y(b), z(c) {}
  /// The point's coordinates as a vector from the origin.
  template <class Point>
  static Vector_3d from_point(const Point& p)
  {
    return Vector_3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  Vector_3d operator+(const Vector_3d& o) const { return Vector_3d(x + o.x, y + o.y, z + o.z); }
  Vector_3d operator-(const Vector_3d& o) const { return Vector_3d(x - o.x, y - o.y, z - o.z); }
  Vector_3d operator-() const { return Vector_3d(-x, -y, -z); }
  Vector_3d operator*(double s) const { return Vector_3d(x * s, y * s, z * s); }
  Vector_3d& operator+=(const Vector_3d& o) { return *this = *this + o; }
  double dot(const Vector_3d& o) const { return x * o.x + y * o.y + z * o.z; }
  Vector_3d cross(const Vector_3d& o) const
  {
    return Vector_3d(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
  }
  double squared_length() const { return dot(*this); }
  double length() const { return std::sqrt(squared_length()); }
};

/// The angle between `u` and `v` in degrees, in [0, 180]: CGAL's
/// `approximate_angle()`, the package's one angle between vectors (kernel
/// vectors call it directly); `if_zero` where either vector is zero and the
/// angle has no meaning (a caller ranking shapes passes the worst value).
inline double approximate_angle(const Vector_3d& u, const Vector_3d& v, double if_zero = 0)
{
  if(!(u.squared_length() > 0) || !(v.squared_length() > 0))
    return if_zero;
  using V = CGAL::Simple_cartesian<double>::Vector_3;
  return CGAL::approximate_angle(V(u.x, u.y, u.z), V(v.x, v.y, v.z));
}

/// Degrees per radian, for the angles the package computes from signed sines
/// and cosines (the fill's fold angles).
constexpr double degrees_per_radian = 180.0 / CGAL_PI;

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_VECTOR_3D_H
