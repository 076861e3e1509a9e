// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// make_semistructured_mesh_3(): the whole pipeline of the package in one call,
// from a B-rep to a finished, checked hybrid mesh. The driver is in
// Semistructured_mesh_3/internal/Pipeline/run_pipeline.h.

#ifndef CGAL_MAKE_SEMISTRUCTURED_MESH_3_H
#define CGAL_MAKE_SEMISTRUCTURED_MESH_3_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Semistructured_mesh_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Semistructured_mesh_result.h>
#include <CGAL/Semistructured_mesh_3/internal/Pipeline/run_pipeline.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {

/// \ingroup PkgSemistructuredMesh3Ref
///
/// Meshes the domain bounded by `brep`: a conforming surface mesh of all
/// patches (`Semistructured_mesh_3::mesh_surface()`), prism layers on the
/// viscous patches (`Semistructured_mesh_3::inflate_layers()`, which computes
/// the quasinormals), the exact prism checks with the removal and collapse of
/// the cells that fail (`Semistructured_mesh_3::remove_invalid_prisms()`),
/// the patches that are not inflated re-triangulated near
/// the layers so they conform to the prism side faces lying on them (a
/// constrained Delaunay triangulation in the patch's plane, smoothed, its new
/// points lifted back onto the reference surface), the interior front (prism tops
/// and the triangles of the patches that are not inflated) checked closed and
/// manifold, the interior filled by the advancing front
/// (`Semistructured_mesh_3::fill_with_tetrahedra()`), and the whole checked by
/// `Semistructured_mesh_3::check_mesh()`. No invalid mesh is ever returned.
///
/// With no viscous patch, or `number_of_layers(0)`, the surface mesh is filled
/// with tetrahedra alone.
///
/// \param brep the B-rep of the domain
/// \param np an optional sequence of named parameters: those below, and those
///        of `mesh_surface()` (sizing: `target_edge_length`,
///        `patch_edge_lengths`, ...), of `compute_quasinormals()` and
///        `inflate_layers()` (`number_of_layers`, `first_layer_height`,
///        `growth_ratio`, `patch_layer_specs`, `flat_junction_angle`, ...), of `remove_invalid_prisms()`
///        (`max_prism_twist_angle`, `neighbour_rings`, `max_layer_step`, ...) and of
///        `fill_with_tetrahedra()` (`sizing_growth_rate`, ...), each passed on
///        to its stage. One sizing field drives the surface, the layers'
///        outer edge and the fill (see `Semistructured_mesh_3::Sizing_field`):
///        the `sizing_field` given, completed by `target_edge_length`,
///        `patch_edge_lengths` and `curvature_tolerance`, its gap part
///        between the viscous patches; the interior aims at it.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{viscous_patches}
///     \cgalParamDescription{the names of the patches to inflate}
///     \cgalParamType{`std::vector<std::string>`} \cgalParamDefault{empty: tetrahedra alone}
///   \cgalParamNEnd
///   \cgalParamNBegin{tetrahedra_only}
///     \cgalParamDescription{split every prism and pyramid into tetrahedra at the end
///                           (`Semistructured_mesh_3::split_into_tetrahedra()`)}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sizing_field}
///     \cgalParamDescription{the sizing field of every stage (a callable `double(const K::Point_3&)` is
///                           taken as its user function)}
///     \cgalParamType{`Semistructured_mesh_3::Sizing_field<K>` or a callable}
///     \cgalParamDefault{the field of `target_edge_length`, `patch_edge_lengths`, `curvature_tolerance`}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_cells}
///     \cgalParamDescription{sizes estimated to make more cells than this (tetrahedra, surface triangles
///                           and prisms) are refused before any meshing, with the estimate}
///     \cgalParamType{`double`} \cgalParamDefault{5e7}
///   \cgalParamNEnd
///   \cgalParamNBegin{layer_transition_ratio}
///     \cgalParamDescription{the layers' transition rule (see `Semistructured_mesh_3::inflate_layers()`);
///                           the result reports the ratio of the last layer's height to the tetrahedron
///                           size on the top faces in any case}
///     \cgalParamType{`double`} \cgalParamDefault{0: off}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress hooks, also handed to the stages}
///     \cgalParamType{a class with the member functions of `Semistructured_mesh_default_visitor`}
///     \cgalParamDefault{`Semistructured_mesh_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the mesh with the report of each stage and the time it took.
///
/// \throws Semistructured_mesh_3::Input_error for a bad option (naming it),
///         e.g. an unknown viscous patch or a growth ratio out of range, or
///         sizes estimated to make more than `max_cells` cells.
/// \throws Semistructured_mesh_3::Meshing_error when a stage cannot make a
///         valid result; the message names the stage and where. Among
///         these: a sheet lost by the surface meshing (see
///         `Semistructured_mesh_3::mesh_surface()`), a viscous patch on which
///         no layer cell stands and no bare wall triangle is left, and a
///         patch of the surface mesh that is not on the boundary of the
///         finished mesh or whose area there differs by more than 1% from its
///         area in the surface mesh (the message names the patch).
template <class K, class NamedParameters = CGAL::parameters::Default_named_parameters>
Semistructured_mesh_3::Semistructured_mesh_result<K>
make_semistructured_mesh_3(const Semistructured_mesh_3::Brep<K>& brep,
                           const NamedParameters& np = CGAL::parameters::default_values())
{
  return Semistructured_mesh_3::internal::Pipeline::run_pipeline(brep, np);
}

} // namespace CGAL

#endif // CGAL_MAKE_SEMISTRUCTURED_MESH_3_H
