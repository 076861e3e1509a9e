// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_OpenFOAM(): a Hybrid_mesh_3 as an OpenFOAM polyMesh (ASCII).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_OPENFOAM_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_OPENFOAM_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/OpenFOAM_writer.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// Options of `write_OpenFOAM()`.
struct OpenFOAM_options
{
  /// Names of the patches written as `type wall` (in group `wall`); the other
  /// patches are `type patch`. Each must be a patch of the mesh.
  std::vector<std::string> wall_patches;
};

/// \ingroup PkgSemistructuredMesh3IO
/// Writes `mesh` as an OpenFOAM polyMesh: the ASCII files `points`, `faces`,
/// `owner`, `neighbour` and `boundary`, with FoamFile headers (read by
/// OpenFOAM v1912 and later).
///
/// `folder` is either a polyMesh folder (its last component is `polyMesh`,
/// e.g. `case/constant/polyMesh`: only the five files are written there), or
/// a case folder: the mesh goes in `folder/constant/polyMesh`, and minimal
/// `controlDict`, `fvSchemes` and `fvSolution` files are added to
/// `folder/system` unless they exist, so that `checkMesh -case folder` runs
/// on it. Missing folders are created; zone
/// files (`cellZones`, `faceZones`, `pointZones`) left in the polyMesh folder
/// by an earlier mesh are removed.
///
/// Cells are numbered tetrahedra first, then pyramids, then prisms, each in
/// the order of `mesh`. Every face is written once, oriented with its normal
/// (right-hand rule) pointing out of its owner, into its neighbour; the
/// internal faces come first in upper-triangular order (by owner, then by
/// neighbour, owner < neighbour), then the boundary faces, patch by patch in
/// the order of the patch ids, each patch one contiguous block of
/// `boundary`. Patches without faces are left out. Orientations come from the
/// cells' outward local faces (`Cell_faces`), not from the boundary faces'
/// own orientation. Coordinates are printed so that they read back exactly.
///
/// \throws Input_error naming the element, face, patch or folder at fault if
/// an element uses a missing vertex or patch, a point is not finite, the mesh
/// has no cell, a patch name is not an OpenFOAM word (empty, holding a blank,
/// quote, slash, backslash, semicolon, brace, parenthesis, `#` or `$`, or
/// starting with a digit, sign or dot), a wall patch is not a patch of the
/// mesh, a cell face bounds no other cell and lies on no patch (an unassigned
/// boundary face), a face is shared by three cells or more, a boundary face
/// lies on no cell, between two cells, or is given twice, or a folder or file
/// cannot be created or written. Nothing is written when the mesh is at fault.
template <class GT>
void write_OpenFOAM(const std::string& folder, const Hybrid_mesh_3<GT>& mesh,
                    const OpenFOAM_options& options = OpenFOAM_options())
{
  internal::write_OpenFOAM(folder, mesh, options.wall_patches);
}

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_WRITE_OPENFOAM_H
