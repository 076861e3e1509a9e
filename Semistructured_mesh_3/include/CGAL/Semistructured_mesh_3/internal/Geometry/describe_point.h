// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// describe_point(): a point as "(x, y, z)" with round-trip precision, for the
// messages that name a vertex of the input or of a mesh.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_DESCRIBE_POINT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_DESCRIBE_POINT_H

#include <CGAL/number_utils.h>

#include <sstream>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class Point_3>
std::string describe_point(const Point_3& p)
{
  std::ostringstream out;
  out.precision(17);
  out << '(' << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ", " << CGAL::to_double(p.z()) << ')';
  return out.str();
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_DESCRIBE_POINT_H
