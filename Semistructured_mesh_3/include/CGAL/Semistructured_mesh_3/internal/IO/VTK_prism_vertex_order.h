// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one vertex order where formats disagree: the prism.
//
// Hybrid_mesh_3 (like Gmsh) lists the bottom triangle (0,1,2) counterclockwise
// seen from the top triangle (3,4,5). VTK's wedge lists it clockwise: "the
// normal of (0,1,2) points away from (3,4,5)" (vtkWedge documentation, its face
// table {0,1,2},{3,5,4},...). SU2 uses VTK's cells (its CPrism face table is
// VTK's), and so do the Medit/GMF tools (MMG's prism face table
// MMG5_idir_pr = {0,1,2},{3,5,4},..., Salome's GMF driver). Swapping 1<->2 and
// 4<->5 turns one order into the other; tetrahedra and pyramids agree
// everywhere and are copied unchanged.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTK_PRISM_VERTEX_ORDER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTK_PRISM_VERTEX_ORDER_H

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// `vtk_prism_vertex_order[i]` is the Hybrid_mesh_3 vertex written at position `i` of a VTK wedge.
constexpr int vtk_prism_vertex_order[6] = {0, 2, 1, 3, 5, 4};

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VTK_PRISM_VERTEX_ORDER_H
