// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Semistructured_mesh_default_visitor: the progress hooks of
// make_semistructured_mesh_3(), empty.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SEMISTRUCTURED_MESH_DEFAULT_VISITOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_SEMISTRUCTURED_MESH_DEFAULT_VISITOR_H

#include <cstddef>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// The visitor of `make_semistructured_mesh_3()` with empty hooks. Derive
/// from it and hide the hooks you need; pass it with
/// `CGAL::parameters::visitor(std::ref(v))`. The same object is handed to
/// the stages, so it also has the hooks of `Layer_inflation_default_visitor`
/// and `Fill_default_visitor` (their phases come between the begin and the
/// end of the stage that runs them).
struct Semistructured_mesh_default_visitor
{
  /// A stage starts: `"surface"`, `"layers"`, `"prism checks"`, `"patches"`,
  /// `"front"`, `"fill"`, `"split"`, `"check"`.
  void on_stage_begin(const char* /*stage*/) {}
  /// The stage ends after `seconds`.
  void on_stage_end(const char* /*stage*/, double /*seconds*/) {}

  /// \name Hooks of the stages
  /// @{
  void on_phase_begin(const char* /*phase*/) {}
  void on_phase_end(const char* /*phase*/, double /*seconds*/) {}
  void on_layer(int /*layer*/, int /*number_of_layers*/) {}
  void on_progress(std::size_t /*number_of_tetrahedra*/, std::size_t /*number_of_front_faces*/) {}
  void on_retreat(std::size_t /*round*/, std::size_t /*stuck_faces*/, std::size_t /*deleted*/) {}
  void on_pocket_filled(std::size_t /*faces*/) {}
  /// @}
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SEMISTRUCTURED_MESH_DEFAULT_VISITOR_H
