// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// compute_quasinormals(): the inflation directions of the viscous patches
// from the solid model (stage 2 of the manual's pipeline page, paper section IV).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_COMPUTE_QUASINORMALS_H
#define CGAL_SEMISTRUCTURED_MESH_3_COMPUTE_QUASINORMALS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_inflation_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/initial_normals.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/junction_constraints.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/make_normals_visible.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/normal_field_statistics.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/smooth_edge_normals.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/smooth_surface_normals.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

namespace internal {

/// compute_quasinormals() on the faces flagged in `inflated_faces` (per face:
/// the viscous patches' and the aprons' of inflate_layers(); empty: the
/// viscous patches' faces).
template <class K, class NamedParameters>
Quasinormal_field<K> compute_quasinormals_on_faces(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                                                   const std::vector<std::string>& viscous_patches,
                                                   std::vector<bool> inflated_faces, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace Q = internal::Quasinormals;
  const int edge_iterations = choose_parameter(get_parameter(np, internal_np::edge_smoothing_iterations), 20);
  const int surface_iterations = choose_parameter(get_parameter(np, internal_np::surface_smoothing_iterations), 20);
  const double weight = choose_parameter(get_parameter(np, internal_np::smoothing_weight), 0.5);
  const double sharp_angle = choose_parameter(get_parameter(np, internal_np::sharp_edge_angle), 300.0);
  if(edge_iterations < 0 || surface_iterations < 0)
    throw Input_error("compute_quasinormals: the smoothing iterations must be >= 0");
  if(!(weight > 0 && weight <= 1))
    throw Input_error("compute_quasinormals: option smoothing_weight must lie in (0, 1], not " +
                      std::to_string(weight));
  if(!(sharp_angle >= 180 && sharp_angle <= 360))
    throw Input_error("compute_quasinormals: option sharp_edge_angle must lie in [180, 360] degrees, not " +
                      std::to_string(sharp_angle));
  if(viscous_patches.empty())
    throw Input_error("compute_quasinormals: no viscous patch given");

  Q::Viscous_surface<K> vs(brep, surface,
                           Q::viscous_patch_flags(surface.patch_names(), viscous_patches, "compute_quasinormals"),
                           std::move(inflated_faces));
  return internal::with_visitor<Layer_inflation_default_visitor>(np, [&](auto& visitor) {
    Quasinormal_field<K> field;
    field.is_node = vs.is_node;
    field.is_viscous_patch = vs.is_viscous_patch;
    field.is_inflated_face = vs.is_inflated_face;
    internal::run_phase(visitor, "vertex normals", [&] {
      field.constraints = Q::find_junction_constraints(vs);
      field.normals = Q::initial_normals(vs, sharp_angle);
      for(auto v : surface.mesh().vertices())
        if(vs.is_node[std::size_t(v)])
          field.normals[std::size_t(v)] =
            Q::constrain_normal(brep, field.constraints[std::size_t(v)], vs.point(v), field.normals[std::size_t(v)]);
    });
    internal::run_phase(visitor, "edge normals",
                        [&] { Q::smooth_edge_normals(vs, field.constraints, field.normals, edge_iterations, weight, sharp_angle); });
    internal::run_phase(visitor, "surface normals",
                        [&] { Q::smooth_surface_normals(vs, field.normals, surface_iterations, weight); });
    internal::run_phase(visitor, "visibility", [&] {
      field.number_of_corrected_normals = Q::make_normals_visible(vs, field.constraints, field.normals);
    });
    for(std::size_t v = 0; v < field.is_node.size(); ++v)
      if(field.is_node[v]) {
        ++field.number_of_nodes;
        if(field.constraints[v].kind != Junction_kind::none)
          ++field.number_of_junction_nodes;
      }
    Q::measure_normal_field(vs, field);
    return field;
  });
}


} // namespace internal

/// \ingroup PkgSemistructuredMesh3Layers
///
/// Computes the quasinormals of the nodes of the viscous patches of
/// `surface` (paper section IV), from the solid model `brep` rather than
/// from the triangulation alone, in three stages:
/// 1. at nodes on B-rep vertices, the average of the adjacent surface
///    normals weighted by the angle of each surface at the vertex; next to a
///    sharp leading or trailing edge (two viscous surfaces whose domain
///    dihedral angle exceeds `sharp_edge_angle`), the average of that
///    estimate without the edge's two surfaces and of the edge's own normal
///    (the mean of its two surface normals), as in the paper's Fig. 7;
/// 2. at nodes on B-rep edges, the mean of the two surface normals, split into
///    its edge-tangent and edge-normal parts, each Laplacian-smoothed along
///    the edge with the vertex values as boundary values (the tangent part is
///    kept along sharp leading and trailing edges);
/// 3. at surface nodes, the model normal, Laplacian-smoothed with the edge
///    values as boundary values.
///
/// Last (beyond the paper), a normal that makes less than half the margin
/// the mean of its faces' normals makes with the flat faces around it is
/// moved into that cone: the first prisms over a coarse triangulation of a
/// narrow concave wedge are then positive.
///
/// A node that touches a patch which is not inflated (inlet, outlet, symmetry,
/// inviscid wall) is a *junction* node: its normal is made tangent to that
/// B-rep surface, or, where it touches two such patches, directed along
/// their common B-rep edge (the direction along the edge is decided by an
/// exact sign). See `Quasinormal_field`.
///
/// \param brep the B-rep the surface mesh was made on
/// \param surface the classified surface mesh of all patches (from `mesh_surface()`)
/// \param viscous_patches the names of the patches to inflate
/// \param np an optional sequence of named parameters among the ones below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{edge_smoothing_iterations}
///     \cgalParamDescription{Jacobi iterations of the smoothing along the B-rep edges}
///     \cgalParamType{`int`} \cgalParamDefault{20}
///   \cgalParamNEnd
///   \cgalParamNBegin{surface_smoothing_iterations}
///     \cgalParamDescription{Jacobi iterations of the smoothing on the surfaces}
///     \cgalParamType{`int`} \cgalParamDefault{20}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_weight}
///     \cgalParamDescription{how far a node moves to the mean of its neighbours in one iteration, in (0, 1]}
///     \cgalParamType{`double`} \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{sharp_edge_angle}
///     \cgalParamDescription{domain dihedral angle (degrees) above which a B-rep edge between two viscous
///                           surfaces is a sharp leading or trailing edge}
///     \cgalParamType{`double`} \cgalParamDefault{300}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress hooks (\cgal's `CGAL::parameters::visitor`)}
///     \cgalParamType{a class with the member functions of `Layer_inflation_default_visitor`}
///     \cgalParamDefault{`Layer_inflation_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Input_error for an unknown patch name, no viscous patch, an
///         unclassified vertex or an option out of range.
/// \throws Meshing_error for a node that cannot slide (it touches three
///         patches that are not inflated, or two that share no B-rep edge
///         there) or whose normal has no part tangent to its constraint.
template <class K, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quasinormal_field<K> compute_quasinormals(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                                          const std::vector<std::string>& viscous_patches,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::compute_quasinormals_on_faces(brep, surface, viscous_patches, {}, np);
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_COMPUTE_QUASINORMALS_H
