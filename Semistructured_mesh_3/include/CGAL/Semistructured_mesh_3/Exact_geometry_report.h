// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact_geometry_report: what snap_to_exact_geometry() moved, and by how much.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_EXACT_GEOMETRY_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_EXACT_GEOMETRY_REPORT_H

#include <cstddef>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
/// What `snap_to_exact_geometry()` did.
struct Exact_geometry_report
{
  /// False when the B-rep has no exact geometry (a tessellated input): nothing was moved.
  bool applied = false;
  std::string geometry; ///< `Exact_surface_geometry::description()`
  std::size_t nodes_on_surfaces = 0, nodes_on_curves = 0; ///< nodes moved onto a surface or a curve
  /// Nodes left on the tessellation: their projection failed, the edge they
  /// lie on is a crease of the tessellation rather than a CAD curve, or the
  /// move would have turned or crossed a face.
  std::size_t nodes_kept = 0;
  /// The largest and mean distance of the moved nodes from the exact geometry
  /// before the move (on the tessellation): the error the move removes.
  double max_distance_before = 0, mean_distance_before = 0;
  /// The largest distance from the exact geometry after it (the projection's residual).
  double max_distance_after = 0;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_EXACT_GEOMETRY_REPORT_H
