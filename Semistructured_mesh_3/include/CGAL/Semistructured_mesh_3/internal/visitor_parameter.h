// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Calls a function with the visitor named in a parameter pack (a copy, or the
// object of a std::ref), or with a default visitor when none is named.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_VISITOR_PARAMETER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_VISITOR_PARAMETER_H

#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <chrono>
#include <type_traits>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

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

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_VISITOR_PARAMETER_H
