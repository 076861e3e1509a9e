// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's named parameters: one list of every tag, by stage (as CGAL
// keeps its own in one list), and how they are read.
//
// CGAL 5.5 generates its tags and the member functions that chain them from
// an X-macro list that an outside package cannot extend. `get_parameter()` is
// generic in the tag, though, and finds a parameter pack through any class
// derived from `CGAL::Named_function_parameters`. So each tag of the list gets
// - the tag `CGAL::Semistructured_mesh_3::internal_np::NAME_t`,
// - the function `CGAL::Semistructured_mesh_3::parameters::NAME(value)`,
// - a member `NAME(value)` of `Semistructured_mesh_3::Named_parameters`, the
//   pack these functions return, so that parameters chain as CGAL's do:
//     SSM::parameters::number_of_layers(12).first_layer_height(1e-3).visitor(std::ref(v))
// CGAL's own `visitor` chains the same way. (The older nested form,
// `NAME(value, further_parameters)`, is still accepted.)

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <chrono>
#include <functional>
#include <type_traits>

// clang-format off
/// Every named parameter of the package, by the stage that reads it.
#define CGAL_SSM3_NAMED_PARAMETER_LIST(X)                                    \
  /* mesh_surface() */                                                       \
  X(target_edge_length) X(patch_edge_lengths) X(curvature_tolerance)         \
  X(surface_mesher) X(max_cells)                                             \
  /* compute_quasinormals() */                                               \
  X(edge_smoothing_iterations) X(surface_smoothing_iterations)               \
  X(smoothing_weight) X(sharp_edge_angle)                                    \
  /* inflate_layers() */                                                     \
  X(number_of_layers) X(first_layer_height) X(growth_ratio)                  \
  X(total_thickness) X(patch_layer_specs) X(thickness_factors)               \
  X(automatic_thickness) X(gap_fraction) X(quasinormals)                     \
  X(layer_transition_ratio) X(flat_junction_angle)                          \
  /* remove_invalid_prisms() */                                              \
  X(max_prism_twist_angle) X(max_prism_skew_angle) X(max_prism_aspect_ratio) \
  X(min_split_dihedral_angle) X(neighbour_rings) X(max_layer_step)           \
  X(max_face_skewness) X(parallel_prism_checks) X(min_thinning_fraction)     \
  /* fill_with_tetrahedra() */                                               \
  X(sizing_growth_rate) X(sizing_field) X(max_retreat_rounds)                \
  X(number_of_optimization_passes)                                           \
  /* make_semistructured_mesh_3() */                                         \
  X(viscous_patches) X(tetrahedra_only)
// clang-format on

namespace CGAL {
namespace Semistructured_mesh_3 {

namespace internal_np {
#define CGAL_SSM3_TAG(NAME) enum NAME##_t { NAME };
CGAL_SSM3_NAMED_PARAMETER_LIST(CGAL_SSM3_TAG)
#undef CGAL_SSM3_TAG
using CGAL::internal_np::visitor;
using CGAL::internal_np::visitor_t;
} // namespace internal_np

/// \ingroup PkgSemistructuredMesh3Ref
/// A pack of named parameters: a `CGAL::Named_function_parameters` (every
/// function of CGAL and of this package reads it as one) whose members chain
/// the package's parameters and CGAL's `visitor`.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  using Pack = CGAL::Named_function_parameters<T, Tag, Base>;

  explicit Named_parameters(const T& value) : Pack(value) {}
  Named_parameters(const T& value, const Base& further) : Pack(value, further) {}

#define CGAL_SSM3_MEMBER(NAME)                                                 \
  template <class Value>                                                       \
  Named_parameters<Value, internal_np::NAME##_t, Pack> NAME(const Value& value) const \
  {                                                                            \
    return Named_parameters<Value, internal_np::NAME##_t, Pack>(value, *this); \
  }
  CGAL_SSM3_NAMED_PARAMETER_LIST(CGAL_SSM3_MEMBER)
  CGAL_SSM3_MEMBER(visitor)
#undef CGAL_SSM3_MEMBER
};

namespace parameters {

#define CGAL_SSM3_FUNCTION(NAME)                                                                             \
  template <class Value>                                                                                     \
  Named_parameters<Value, internal_np::NAME##_t> NAME(const Value& value)                                    \
  {                                                                                                          \
    return Named_parameters<Value, internal_np::NAME##_t>(value);                                            \
  }                                                                                                          \
  template <class Value, class T, class Tag, class Base>                                                     \
  Named_parameters<Value, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>> NAME(        \
    const Value& value, const CGAL::Named_function_parameters<T, Tag, Base>& further)                        \
  {                                                                                                          \
    return Named_parameters<Value, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>>(   \
      value, further);                                                                                       \
  }
CGAL_SSM3_NAMED_PARAMETER_LIST(CGAL_SSM3_FUNCTION)
#undef CGAL_SSM3_FUNCTION

} // namespace parameters

namespace internal {

// A parameter passed as `std::ref(x)` is used in place; one passed by value is
// used through the copy the parameter pack holds.
template <class T>
struct Unwrap_reference
{
  using type = T;
  static T& get(T& t) { return t; }
};

template <class T>
struct Unwrap_reference<std::reference_wrapper<T>>
{
  using type = T;
  static T& get(std::reference_wrapper<T>& r) { return r.get(); }
};

/// Calls `function` with the visitor named in the parameter pack `np` (a
/// copy, or the object of a std::ref), or with a `DefaultVisitor` when none is
/// named.
template <class DefaultVisitor, class NamedParameters, class Function>
decltype(auto) with_visitor(const NamedParameters& np, Function&& function)
{
  using CGAL::parameters::get_parameter;
  using Visitor_parameter = std::decay_t<decltype(get_parameter(np, CGAL::internal_np::visitor))>;
  if constexpr(std::is_same<Visitor_parameter, CGAL::internal_np::Param_not_found>::value) {
    DefaultVisitor visitor;
    return function(visitor);
  } else {
    Visitor_parameter held = get_parameter(np, CGAL::internal_np::visitor);
    return function(Unwrap_reference<Visitor_parameter>::get(held));
  }
}

/// Runs `step` between the visitor's `on_phase_begin` and `on_phase_end`.
template <class Visitor, class Step>
void run_phase(Visitor& visitor, const char* phase, Step&& step)
{
  visitor.on_phase_begin(phase);
  const auto start = std::chrono::steady_clock::now();
  step();
  visitor.on_phase_end(phase, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_NAMED_PARAMETERS_H
