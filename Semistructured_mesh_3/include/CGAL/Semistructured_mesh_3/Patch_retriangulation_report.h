// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Patch_retriangulation_report: what the re-triangulation of a patch that is
// not inflated but touches the layers did.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_PATCH_RETRIANGULATION_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_PATCH_RETRIANGULATION_REPORT_H

#include <cstddef>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// One patch that is not inflated but carries prism side faces: its
/// triangles near the layers were replaced by a constrained Delaunay
/// triangulation that conforms to those faces, piece by piece (a connected
/// part of one sheet of the patch around the layer strips on it).
struct Patch_retriangulation_report
{
  std::string patch;
  std::size_t pieces = 0;               ///< pieces re-triangulated, each on its own
  std::size_t parameterised_pieces = 0; ///< of those, the curved ones triangulated in a conformal chart
  std::size_t rings = 0;              ///< most rings of triangles around the layers that were replaced in a piece
  std::size_t replaced_triangles = 0; ///< original triangles removed
  std::size_t new_triangles = 0;      ///< triangles made in their place
  std::size_t strip_faces = 0;        ///< faces of the layer region lying on the patch
  double min_angle_before = 180;      ///< smallest angle (degrees) of the replaced triangles
  double min_angle_after = 180;       ///< smallest angle of the new ones
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_PATCH_RETRIANGULATION_REPORT_H
