// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Patch_triangles: what retriangulate_patches() gives, the boundary
// triangles that are not on a layer cell.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_PATCH_TRIANGLES_H
#define CGAL_SEMISTRUCTURED_MESH_3_PATCH_TRIANGLES_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Patch_retriangulation_report.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The boundary triangles of a layered mesh that no layer cell stands on, in
/// the numbering of the layer stack's mesh, each oriented out of the domain.
struct Patch_triangles
{
  /// The triangles of the patches that are not inflated.
  std::vector<std::array<Vertex_index, 3>> triangles;
  /// The patch of each of `triangles`.
  std::vector<Patch_id> patches;
  /// One report per re-triangulated piece of a patch.
  std::vector<Patch_retriangulation_report> reports;
  /// The wall faces of the columns left with no cell.
  std::vector<std::array<Vertex_index, 3>> bare_wall_triangles;
  /// The (viscous) patch of each of `bare_wall_triangles`.
  std::vector<Patch_id> bare_wall_patches;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_PATCH_TRIANGLES_H
