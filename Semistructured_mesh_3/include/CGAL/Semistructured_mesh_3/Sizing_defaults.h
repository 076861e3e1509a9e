// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sizing_defaults: the size every stage takes when none is given.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SIZING_DEFAULTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_SIZING_DEFAULTS_H

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Sizing
///
/// The defaults of the sizing field: with no `target_edge_length` (nor a
/// field's `global_size`), the target edge length is the B-rep's
/// bounding-box diagonal divided by `edges_per_diagonal`.
struct Sizing_defaults
{
  static constexpr double edges_per_diagonal = 20;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SIZING_DEFAULTS_H
