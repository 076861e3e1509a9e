// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of mesh_surface(): target_edge_length,
// patch_edge_lengths, curvature_tolerance, surface_mesher. They are declared
// with the package's other tags in internal/named_parameters.h; until that
// header is part of the package, they are declared here the same way.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_SURFACE_PARAMETERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_SURFACE_PARAMETERS_H

#if __has_include(<CGAL/Semistructured_mesh_3/internal/named_parameters.h>)
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>
#else
#include <CGAL/Named_function_parameters.h>

#define CGAL_SSM3_MESH_SURFACE_PARAMETER(NAME)                                                               \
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

CGAL_SSM3_MESH_SURFACE_PARAMETER(target_edge_length)
CGAL_SSM3_MESH_SURFACE_PARAMETER(patch_edge_lengths)
CGAL_SSM3_MESH_SURFACE_PARAMETER(curvature_tolerance)
CGAL_SSM3_MESH_SURFACE_PARAMETER(surface_mesher)
#undef CGAL_SSM3_MESH_SURFACE_PARAMETER
#endif

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_SURFACE_PARAMETERS_H
