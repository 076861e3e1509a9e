// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// make_sizing_field(): the one sizing field that make_semistructured_mesh_3()
// gives every stage, for a caller who runs the stages one by one.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_MAKE_SIZING_FIELD_H
#define CGAL_SEMISTRUCTURED_MESH_3_MAKE_SIZING_FIELD_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/sizing_parameters.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Sizing
///
/// The sizing field of the named parameters `np`, bound to `brep`: the
/// `sizing_field` given (a `Sizing_field`, or any callable taken as its user
/// function), completed by `target_edge_length` (default: 1/20 of the bounding
/// box's diagonal), `patch_edge_lengths` and `curvature_tolerance`, with the
/// gaps between the `viscous_patches` refined (see the user manual, "Sizing").
/// It is the field `make_semistructured_mesh_3()` passes to every stage;
/// passed as `sizing_field` to `mesh_surface()`, `inflate_layers()` and
/// `fill_with_tetrahedra()`, it makes the same mesh.
///
/// \throws Input_error for a size out of range or a patch name the B-rep does not have.
template <class K, class NamedParameters = CGAL::parameters::Default_named_parameters>
Sizing_field<K> make_sizing_field(const Brep<K>& brep, const std::vector<std::string>& viscous_patches = {},
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::sizing_field_of(brep, np, viscous_patches, "make_sizing_field");
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_MAKE_SIZING_FIELD_H
