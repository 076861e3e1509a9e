// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact_surface_geometry: the exact surfaces and curves a tessellated input
// approximates (CAD faces and edges), which the surface stage projects its
// nodes onto (snap_to_exact_geometry()). Plain doubles: the CAD reader that
// implements it is compiled apart from CGAL's headers.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_EXACT_SURFACE_GEOMETRY_H
#define CGAL_SEMISTRUCTURED_MESH_3_EXACT_SURFACE_GEOMETRY_H

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
///
/// The exact geometry behind a tagged surface (see `Tagged_surface_mesh::exact_geometry()`):
/// each triangle of the tessellation approximates a surface, each edge of it
/// that lies on a curve of the model (a CAD edge) approximates that curve.
/// `IO::read_cad()` gives one made of OpenCASCADE's surfaces and curves.
///
/// The projections are not required to be thread-safe: the package calls
/// them from one thread.
class Exact_surface_geometry
{
public:
  using Point = std::array<double, 3>;
  virtual ~Exact_surface_geometry() = default;

  /// The point of the surface that triangle `triangle` of the tessellation
  /// approximates closest to `p` (a point near that triangle), or nothing if
  /// the projection fails.
  virtual std::optional<Point> project_on_surface(std::size_t triangle, const Point& p) const = 0;

  /// The point closest to `p` of the curve that the tessellation edge from
  /// `a` to `b` (its two vertices' coordinates) lies on, or nothing if that
  /// edge lies on no curve of the model.
  virtual std::optional<Point> project_on_curve(const Point& a, const Point& b, const Point& p) const = 0;

  /// What the geometry is, for reports ("OpenCASCADE surfaces of wing.step").
  virtual std::string description() const = 0;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_EXACT_SURFACE_GEOMETRY_H
