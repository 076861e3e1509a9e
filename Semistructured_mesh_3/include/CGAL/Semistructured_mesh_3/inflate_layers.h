// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// inflate_layers(): the prism layers on the viscous patches (stage 2 of the
// manual's pipeline page, paper section III), with junction nodes sliding on the
// patches that are not inflated.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INFLATE_LAYERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INFLATE_LAYERS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_inflation_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/Layer_inflater.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/viscous_patch_flags.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// Inflates the viscous patches of `surface` into layers of prisms.
///
/// Each node (vertex of a viscous face) gets its quasinormal
/// (`compute_quasinormals()`, or the field passed as `quasinormals`), its
/// number of layers (that of its patches, see `Layer_stack`), its
/// thickness (the layer heights' sum, lowered by the thickness field), and
/// then, layer after layer, a new point at height
/// `s * first_layer_height * growth_ratio^(k-1)` along its normal, `s` being
/// its thickness over the nominal one. A junction node is snapped after each
/// layer to the closest point of the B-rep surface or edge it slides on, so
/// its whole column lies on that patch.
///
/// The thickness field is the product of `thickness_factors` (per node, if
/// given) and, with `automatic_thickness`, of limits that thin the stack
/// where the normals converge (no layer's triangle keeps less than 30% of its
/// area, or of its height seen along a node's normal: a column never crosses
/// the triangle below),
/// where the wall faces another surface nearby (at most 40% of the free
/// distance along the normal) and where the thickness would change by more
/// than 0.2 per unit length from node to node. Then the prisms are built and
/// judged exactly as `check_mesh()` does (every tetrahedron of every
/// admissible split positive); the columns with an invalid cell above a
/// valid first prism are thinned (by 0.7, at most 12 rounds, neighbours
/// following through the gradient limit). A column whose first prism is
/// invalid is kept: its normal is at fault, and the prism removal stage
/// deals with it. Crossings between prisms of distant columns are not
/// looked for here either.
///
/// \param brep the B-rep the surface mesh was made on
/// \param surface the classified surface mesh of all patches
/// \param viscous_patches the names of the patches to inflate
/// \param np an optional sequence of named parameters among the ones below,
///        and those of `compute_quasinormals()`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_layers}
///     \cgalParamDescription{the number of prism layers (in [1, 1000]) of the patches that do not set their own}
///     \cgalParamType{`int`} \cgalParamDefault{10, or from `total_thickness`}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_layer_height}
///     \cgalParamDescription{the height of the layer at the wall}
///     \cgalParamType{`double`} \cgalParamDefault{1e-3 of the diagonal of the bounding box}
///   \cgalParamNEnd
///   \cgalParamNBegin{growth_ratio}
///     \cgalParamDescription{the ratio of a layer's height to the one below, in [1, 5]}
///     \cgalParamType{`double`} \cgalParamDefault{1.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{total_thickness}
///     \cgalParamDescription{instead of `number_of_layers`: the stack takes the number of layers whose total
///                           height is closest to it}
///     \cgalParamType{`double`} \cgalParamDefault{unused}
///   \cgalParamNEnd
///   \cgalParamNBegin{patch_layer_specs}
///     \cgalParamDescription{first height, ratio and number of layers (or total thickness) for some viscous
///                           patches, by name (a field left at 0 takes the global value); a node on several
///                           viscous patches takes the smallest first height and ratio and the largest number
///                           of layers, and the number of layers rises by one per ring of nodes toward a patch
///                           with more (see `Layer_stack`)}
///     \cgalParamType{`std::map<std::string, Layer_spec>`} \cgalParamDefault{empty}
///   \cgalParamNEnd
///   \cgalParamNBegin{thickness_factors}
///     \cgalParamDescription{a factor of the stack's thickness per surface vertex (indexed by vertex index;
///                           only the nodes' values are read), positive}
///     \cgalParamType{`std::vector<double>`} \cgalParamDefault{all 1}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_thickness}
///     \cgalParamDescription{thin the stack at converging normals and small gaps (see above)}
///     \cgalParamType{`bool`} \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{gap_fraction}
///     \cgalParamDescription{the most of the free distance in front of the wall (along the normal, to the
///                           first face met: an opposite wall, another body) that the stack may fill, so
///                           that two facing walls each keep every layer in a gap, thinned, in (0, 1)}
///     \cgalParamType{`double`} \cgalParamDefault{0.4}
///   \cgalParamNEnd
///   \cgalParamNBegin{layer_transition_ratio}
///     \cgalParamDescription{the transition rule at the layers' outer edge: each node takes the number of
///                           layers whose last height is closest to this ratio times the local tetrahedron
///                           size (the mean length of its surface edges, which follow the sizing field);
///                           its patches' numbers of layers are then ignored. 0: off}
///     \cgalParamType{`double`, 0 or in [0.05, 10]} \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{flat_junction_angle}
///     \cgalParamDescription{where a viscous patch continues into a patch that is not inflated with the
///                           model's normals at most this many degrees apart all along their B-rep edge (a
///                           flat plate's leading edge on the symmetry plane ahead of it, a wall whose other
///                           half is inviscid), the
///                           layers go on past the junction over an apron of that patch, up to where it
///                           meets another patch at an angle, their thickness falling linearly from the
///                           wall's to a quarter of it over 6 stack thicknesses, instead of sliding on it:
///                           every face of the viscous patch keeps all its layers. The apron's cells stand
///                           on faces that keep their patch. An apron that would reach the nodes of another
///                           junction (it would end inside its patch, its outer prisms flat) is none. 0: no
///                           aprons (every junction slides). Not used with `quasinormals` (a given field
///                           has its own faces)}
///     \cgalParamType{`double`, in [0, 60]} \cgalParamDefault{30}
///   \cgalParamNEnd
///   \cgalParamNBegin{quasinormals}
///     \cgalParamDescription{the normals to use, computed before with the same viscous patches}
///     \cgalParamType{`Quasinormal_field<K>`} \cgalParamDefault{computed by `compute_quasinormals()` with `np`}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress hooks (\cgal's `CGAL::parameters::visitor`)}
///     \cgalParamType{a class with the member functions of `Layer_inflation_default_visitor`}
///     \cgalParamDefault{`Layer_inflation_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Input_error for an option out of range, an unknown or non-viscous
///         patch name, or a quasinormal field of another surface.
/// \throws Meshing_error as `compute_quasinormals()`.
template <class K, class NamedParameters = CGAL::parameters::Default_named_parameters>
Layer_stack<K> inflate_layers(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                              const std::vector<std::string>& viscous_patches,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace L = internal::Layer_inflation;

  L::Inflation_settings settings;
  Layer_spec& default_spec = settings.default_spec;
  default_spec.first_layer_height =
    choose_parameter(get_parameter(np, internal_np::first_layer_height),
                     Layer_defaults::first_layer_height_fraction * brep.bbox_diagonal());
  default_spec.growth_ratio = choose_parameter(get_parameter(np, internal_np::growth_ratio), Layer_defaults::growth_ratio);
  L::check_layer_spec(default_spec, "");
  constexpr bool layers_given = !is_default_parameter<NamedParameters, internal_np::number_of_layers_t>::value;
  constexpr bool thickness_given = !is_default_parameter<NamedParameters, internal_np::total_thickness_t>::value;
  static_assert(!(layers_given && thickness_given),
                "inflate_layers: give number_of_layers or total_thickness, not both");
  int& layers = settings.number_of_layers;
  layers = choose_parameter(get_parameter(np, internal_np::number_of_layers), Layer_defaults::number_of_layers);
  if constexpr(thickness_given)
    layers = L::layers_for_thickness(default_spec, get_parameter(np, internal_np::total_thickness));
  if(layers < 1 || layers > 1000)
    throw Input_error("inflate_layers: number_of_layers must lie in [1, 1000], not " + std::to_string(layers));
  settings.automatic_thickness = choose_parameter(get_parameter(np, internal_np::automatic_thickness), true);
  double& gap_fraction = settings.thickness.gap_fraction;
  gap_fraction = choose_parameter(get_parameter(np, internal_np::gap_fraction), gap_fraction);
  if(!(gap_fraction > 0 && gap_fraction < 1))
    throw Input_error("inflate_layers: gap_fraction must lie in (0, 1), not " + std::to_string(gap_fraction));
  const double transition = choose_parameter(get_parameter(np, internal_np::layer_transition_ratio), 0.0);
  if(!(transition == 0 || (transition >= 0.05 && transition <= 10)))
    throw Input_error("inflate_layers: layer_transition_ratio must be 0 (off) or lie in [0.05, 10], not " +
                      std::to_string(transition));
  settings.transition_ratio = transition;
  settings.patch_specs =
    choose_parameter(get_parameter(np, internal_np::patch_layer_specs), std::map<std::string, Layer_spec>());
  settings.thickness_factors =
    choose_parameter(get_parameter(np, internal_np::thickness_factors), std::vector<double>());
  const std::vector<double>& factors = settings.thickness_factors;
  if(!factors.empty() && factors.size() != surface.number_of_vertices())
    throw Input_error("inflate_layers: thickness_factors has " + std::to_string(factors.size()) +
                      " values but the surface mesh has " + std::to_string(surface.number_of_vertices()) +
                      " vertices");

  double& flat_angle = settings.flat_junction_angle;
  flat_angle = choose_parameter(get_parameter(np, internal_np::flat_junction_angle), flat_angle);
  if(!(flat_angle >= 0 && flat_angle <= 60))
    throw Input_error("inflate_layers: flat_junction_angle must lie in [0, 60] degrees (0: no aprons), not " +
                      std::to_string(flat_angle));

  return internal::with_visitor<Layer_inflation_default_visitor>(np, [&](auto& visitor) {
    Quasinormal_field<K> field;
    const auto flags = internal::viscous_patch_flags(surface.patch_names(), viscous_patches, "inflate_layers");
    using Given = std::decay_t<decltype(get_parameter(np, internal_np::quasinormals))>;
    constexpr bool given = !std::is_same<Given, CGAL::internal_np::Param_not_found>::value;
    // the aprons past flat junctions, where the normals are computed here (a field given has its own faces)
    const L::Inflated_faces faces = L::find_inflated_faces<K>(
      brep, surface, flags, L::nominal_patch_thickness(surface.patch_names(), flags, settings), given ? 0.0 : flat_angle);
    if constexpr(!given)
      field = internal::compute_quasinormals_on_faces(brep, surface, viscous_patches,
                                                      faces.number_of_apron_faces > 0 ? faces.inflated
                                                                                      : std::vector<bool>(),
                                                      np);
    else {
      field = get_parameter(np, internal_np::quasinormals);
      if(field.normals.size() != surface.number_of_vertices() || field.is_viscous_patch != flags ||
         (!field.is_inflated_face.empty() && field.is_inflated_face != faces.inflated))
        throw Input_error("inflate_layers: the quasinormals given were computed on another surface or with "
                          "other viscous patches");
    }
    Layer_stack<K> stack = L::Layer_inflater<K>(brep, surface, field, faces, settings).run(visitor);
    stack.number_of_apron_faces = faces.number_of_apron_faces;
    return stack;
  });
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INFLATE_LAYERS_H
