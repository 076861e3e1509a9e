// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's own named parameters. CGAL 5.5 generates its tags from one
// X-macro list that an outside package cannot extend, but `get_parameter()` is
// generic in the tag and `Named_function_parameters` has a public constructor,
// so a package can define its own tags as below. Each stage adds its tags here
// with `CGAL_SSM3_ADD_NAMED_PARAMETER`, one line per tag, here or in a header of
// its own that includes this one.
//
// Usage (CGAL's tags chain after ours as members; ours nest):
//   SSM::parameters::sizing_growth_rate(1.2, SSM::parameters::max_retreat_rounds(4)).visitor(v)

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <functional>

// Defines the tag `CGAL::Semistructured_mesh_3::internal_np::NAME_t` and the function
// `CGAL::Semistructured_mesh_3::parameters::NAME(value [, further_parameters])`.
#define CGAL_SSM3_ADD_NAMED_PARAMETER(NAME)                                                                  \
  namespace CGAL {                                                                                           \
  namespace Semistructured_mesh_3 {                                                                          \
  namespace internal_np {                                                                                    \
  enum NAME##_t { NAME };                                                                                    \
  }                                                                                                          \
  namespace parameters {                                                                                     \
  template <class Value>                                                                                     \
  CGAL::Named_function_parameters<Value, internal_np::NAME##_t> NAME(const Value& value)                     \
  {                                                                                                          \
    return CGAL::Named_function_parameters<Value, internal_np::NAME##_t>(value);                             \
  }                                                                                                          \
  template <class Value, class T, class Tag, class Base>                                                     \
  CGAL::Named_function_parameters<Value, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>> \
  NAME(const Value& value, const CGAL::Named_function_parameters<T, Tag, Base>& further)                     \
  {                                                                                                          \
    return CGAL::Named_function_parameters<Value, internal_np::NAME##_t,                                     \
                                           CGAL::Named_function_parameters<T, Tag, Base>>(value, further);   \
  }                                                                                                          \
  }                                                                                                          \
  }                                                                                                          \
  }

// ---- mesh_surface() ---------------------------------------------------------
CGAL_SSM3_ADD_NAMED_PARAMETER(target_edge_length)
CGAL_SSM3_ADD_NAMED_PARAMETER(patch_edge_lengths)
CGAL_SSM3_ADD_NAMED_PARAMETER(curvature_tolerance)
CGAL_SSM3_ADD_NAMED_PARAMETER(surface_mesher)
CGAL_SSM3_ADD_NAMED_PARAMETER(max_cells)

// ---- fill_with_tetrahedra() -------------------------------------------------
CGAL_SSM3_ADD_NAMED_PARAMETER(sizing_growth_rate)
CGAL_SSM3_ADD_NAMED_PARAMETER(sizing_field)
CGAL_SSM3_ADD_NAMED_PARAMETER(max_retreat_rounds)
CGAL_SSM3_ADD_NAMED_PARAMETER(number_of_optimization_passes)

namespace CGAL {
namespace Semistructured_mesh_3 {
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

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_NAMED_PARAMETERS_H
