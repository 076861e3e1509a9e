// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shape measures of a tetrahedron, in doubles: they rank candidates and drive
// the optimisation, they never decide validity (orientation does that, exactly).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_TETRAHEDRON_QUALITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_TETRAHEDRON_QUALITY_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Vector_3d.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Mean ratio 12 (3V)^(2/3) / sum of squared edge lengths: 1 for the regular
/// tetrahedron, tending to 0 for every degenerate shape (slivers included);
/// negative for an inverted one.
inline double mean_ratio(const Vector_3d& p0, const Vector_3d& p1, const Vector_3d& p2, const Vector_3d& p3)
{
  const Vector_3d e1 = p1 - p0, e2 = p2 - p0, e3 = p3 - p0;
  const double six_volume = e1.dot(e2.cross(e3));
  const double sum = e1.squared_length() + e2.squared_length() + e3.squared_length() +
                     (p2 - p1).squared_length() + (p3 - p1).squared_length() + (p3 - p2).squared_length();
  if(!(sum > 0))
    return -1;
  if(six_volume <= 0)
    return six_volume / sum - 1e-300; // strictly negative: worse than any valid shape
  return 12.0 * std::cbrt(0.25 * six_volume * six_volume) / sum;
}

/// The six dihedral angles, in degrees, at edges 01, 02, 03, 12, 13, 23.
inline std::array<double, 6> dihedral_angles(const Vector_3d& p0, const Vector_3d& p1, const Vector_3d& p2,
                                             const Vector_3d& p3)
{
  const Vector_3d* p[4] = {&p0, &p1, &p2, &p3};
  static const int edge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  std::array<double, 6> angles{};
  for(int e = 0; e < 6; ++e) {
    const Vector_3d axis = *p[edge[e][1]] - *p[edge[e][0]];
    const Vector_3d n1 = axis.cross(*p[edge[e][2]] - *p[edge[e][0]]);
    const Vector_3d n2 = axis.cross(*p[edge[e][3]] - *p[edge[e][0]]);
    angles[std::size_t(e)] = approximate_angle(n1, n2);
  }
  return angles;
}

/// The smallest of the six dihedral angles, in degrees: the same value as the least
/// of `dihedral_angles` (the angle falls as its cosine grows, so the smallest angle
/// is the arc cosine of the largest cosine, computed the same way), with one arc
/// cosine instead of six: the fill asks for it for every candidate and every move.
inline double least_dihedral_angle(const Vector_3d& p0, const Vector_3d& p1, const Vector_3d& p2, const Vector_3d& p3)
{
  const Vector_3d* p[4] = {&p0, &p1, &p2, &p3};
  static const int edge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  double largest_cosine = -1;
  for(int e = 0; e < 6; ++e) {
    const Vector_3d axis = *p[edge[e][1]] - *p[edge[e][0]];
    const Vector_3d n1 = axis.cross(*p[edge[e][2]] - *p[edge[e][0]]);
    const Vector_3d n2 = axis.cross(*p[edge[e][3]] - *p[edge[e][0]]);
    // As CGAL::approximate_angle: a zero normal gives the angle 0 (cosine 1).
    const double uu = n1.squared_length(), vv = n2.squared_length();
    if(!(uu > 0) || !(vv > 0))
      return 0;
    const double product = std::sqrt(uu * vv);
    if(product == 0)
      return 0;
    largest_cosine = (std::max)(largest_cosine, (std::min)(1.0, n1.dot(n2) / product));
  }
  return std::acos(largest_cosine) * 180. / CGAL_PI;
}

/// The smallest of the six dihedral angles, in degrees; negative for an
/// inverted or flat tetrahedron, so that it ranks below every valid shape.
inline double min_dihedral_angle(const Vector_3d& p0, const Vector_3d& p1, const Vector_3d& p2, const Vector_3d& p3)
{
  const double six_volume = (p1 - p0).dot((p2 - p0).cross(p3 - p0));
  if(!(six_volume > 0))
    return -1;
  return least_dihedral_angle(p0, p1, p2, p3);
}

/// What the optimisation raises: the worst mean ratio (the shape as a whole),
/// or the worst dihedral angle (slivers, caps and wedges that the mean ratio
/// ranks fair enough).
enum class Shape_measure { mean_ratio, min_dihedral_angle };

inline double shape_quality(Shape_measure m, const Vector_3d& p0, const Vector_3d& p1, const Vector_3d& p2, const Vector_3d& p3)
{
  return m == Shape_measure::mean_ratio ? mean_ratio(p0, p1, p2, p3) : min_dihedral_angle(p0, p1, p2, p3);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_TETRAHEDRON_QUALITY_H
