// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// retriangulate_patches(): stage 4 of the manual's pipeline page. The patches
// that are not inflated, re-triangulated where the layers' side faces meet
// them, so that the surface and the layer region share their edges.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_RETRIANGULATE_PATCHES_H
#define CGAL_SEMISTRUCTURED_MESH_3_RETRIANGULATE_PATCHES_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Patch_triangles.h>
#include <CGAL/Semistructured_mesh_3/Prism_layer_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/viscous_patch_flags.h>
#include <CGAL/Semistructured_mesh_3/internal/Patch_retriangulation/retriangulate_patches_along_layers.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The triangles of the patches that are not inflated, in the numbering of
/// `stack.mesh`: each piece of such a patch that the layer region touches is
/// re-triangulated in a chart of its own (a plane, or a conformal map for a
/// curved piece) with the edges of the layers' side faces as constraints, its
/// new points put back on the piece's own sheet of the B-rep and appended to
/// `stack.mesh`; the faces away from the layers are kept as they are. The wall
/// faces of the columns the prism removal emptied are returned too, on their
/// viscous patch.
///
/// \param brep the B-rep the surface was meshed on
/// \param surface the classified surface mesh the layers were inflated from
/// \param viscous_patches the inflated patches, as given to `inflate_layers()`
/// \param stack the layer stack after `remove_invalid_prisms()` (or as inflated)
/// \param removal the report of `remove_invalid_prisms()` on `stack`; a
///        default one if the stack is as inflated
///
/// \throws Input_error for a viscous patch name that is no patch of `surface`.
/// \throws Meshing_error naming the patch, the piece, a point and the reason
///         when a piece cannot be re-triangulated.
template <class K>
Patch_triangles retriangulate_patches(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                                      const std::vector<std::string>& viscous_patches, Layer_stack<K>& stack,
                                      const Prism_layer_report& removal = Prism_layer_report())
{
  const std::vector<bool> is_viscous =
    internal::viscous_patch_flags(surface.patch_names(), viscous_patches, "retriangulate_patches");
  return internal::Patch_retriangulation::retriangulate_patches_along_layers(
    brep, surface, is_viscous, stack, removal.new_vertex_index, removal.removed_columns);
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_RETRIANGULATE_PATCHES_H
