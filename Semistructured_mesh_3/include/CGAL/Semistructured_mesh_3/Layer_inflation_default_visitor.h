// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The hooks `compute_quasinormals()` and `inflate_layers()` call while they
// work, for progress bars and logs: the algorithms print nothing.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_LAYER_INFLATION_DEFAULT_VISITOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_LAYER_INFLATION_DEFAULT_VISITOR_H

#include <cstddef>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
/// The visitor of `compute_quasinormals()` and `inflate_layers()` with empty
/// hooks. Derive from it and hide the hooks you need; pass it with
/// `CGAL::parameters::visitor(std::ref(v))` to keep the state in `v`.
struct Layer_inflation_default_visitor
{
  /// A phase starts: `"vertex normals"`, `"edge normals"`, `"surface normals"`,
  /// `"visibility"`, `"thickness"`, `"layers"`, `"prisms"`.
  void on_phase_begin(const char* /*phase*/) {}
  /// The phase ends after `seconds`.
  void on_phase_end(const char* /*phase*/, double /*seconds*/) {}
  /// Layer `layer` (1 at the wall) of `number_of_layers` has been placed.
  void on_layer(int /*layer*/, int /*number_of_layers*/) {}
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_LAYER_INFLATION_DEFAULT_VISITOR_H
