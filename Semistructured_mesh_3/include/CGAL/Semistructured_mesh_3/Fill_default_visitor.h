// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The hooks `fill_with_tetrahedra()` calls while it works, for progress bars
// and logs: the mesher itself prints nothing.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_FILL_DEFAULT_VISITOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_FILL_DEFAULT_VISITOR_H

#include <cstddef>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// The visitor of `fill_with_tetrahedra()` with empty hooks. Derive from it and
/// hide the hooks you need; pass it with `CGAL::parameters::visitor(std::ref(v))`
/// to keep the state in `v` (a visitor passed by value is copied).
struct Fill_default_visitor
{
  /// A phase starts: `"input checks"`, `"sizing"`, `"advancing front"`, `"closure"`, `"optimization"`.
  void on_phase_begin(const char* /*phase*/) {}
  /// The phase ends after `seconds`.
  void on_phase_end(const char* /*phase*/, double /*seconds*/) {}
  /// Called every few thousand tetrahedra during the front loop.
  void on_progress(std::size_t /*number_of_tetrahedra*/, std::size_t /*number_of_front_faces*/) {}
  /// A retreat round deleted `deleted` tetrahedra around `stuck_faces` faces that could not advance.
  void on_retreat(std::size_t /*round*/, std::size_t /*stuck_faces*/, std::size_t /*deleted*/) {}
  /// A pocket of `faces` faces was closed from one interior point.
  void on_pocket_filled(std::size_t /*faces*/) {}
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_FILL_DEFAULT_VISITOR_H
