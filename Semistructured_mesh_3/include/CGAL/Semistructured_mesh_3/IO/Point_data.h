// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point_data and Cell_data: named per-vertex and per-cell arrays (scalars or
// vectors) that a writer stores next to the mesh, e.g. the layer normals or
// what each wall face kept, for viewing in ParaView.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_POINT_DATA_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_POINT_DATA_H

#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// A per-vertex data array: `values` holds `number_of_components` numbers per
/// vertex, vertex after vertex (`values[v * number_of_components + c]`), so
/// its size must be `number_of_components * mesh.number_of_vertices()`.
struct Point_data
{
  std::string name;             ///< the array name shown by the viewer
  int number_of_components = 1; ///< 1 for a scalar, 3 for a vector, ...
  std::vector<double> values;   ///< vertex-major values
};

/// \ingroup PkgSemistructuredMesh3IO
/// A per-cell data array: `values` holds `number_of_components` numbers per
/// element, in the order the writers list the elements: `mesh.tetrahedra()`,
/// `mesh.pyramids()`, `mesh.prisms()`, then the boundary faces
/// `mesh.boundary_triangles()`, `mesh.boundary_quadrilaterals()`; so its size
/// is `number_of_components * (mesh.number_of_cells() + mesh.number_of_boundary_faces())`.
struct Cell_data
{
  std::string name;             ///< the array name shown by the viewer
  int number_of_components = 1; ///< 1 for a scalar, 3 for a vector, ...
  std::vector<double> values;   ///< element-major values
};

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_POINT_DATA_H
