// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// split_into_tetrahedra(): a pure tetrahedral mesh from a hybrid one (paper
// section V, stage 7 of the manual's pipeline page).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SPLIT_INTO_TETRAHEDRA_H
#define CGAL_SEMISTRUCTURED_MESH_3_SPLIT_INTO_TETRAHEDRA_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/Tetrahedral_split/edge_direction_split.h>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// Returns `mesh` with every prism divided into three tetrahedra and every
/// pyramid into two, by the edge-direction rule of the paper (section V):
/// the vertices are visited in the order of their index, and every edge not
/// yet directed points to the vertex being visited (to its smaller index).
/// Each quadrilateral face is cut by the diagonal through its smallest
/// vertex, so two cells sharing a quadrilateral cut it alike, and the
/// boundary quadrilaterals are cut the same way into two boundary triangles
/// of their patch. No prism gets one of the two edge orientations that admit
/// no split, whatever the triangulation.
///
/// The tetrahedra keep the region and layer of their cell; the points,
/// tetrahedra, boundary triangles and patches of `mesh` are kept as they are.
/// The split is one of the admissible splits `check_mesh()` judges: a valid
/// cell gives positive tetrahedra.
template <class GT>
Hybrid_mesh_3<GT> split_into_tetrahedra(const Hybrid_mesh_3<GT>& mesh)
{
  Hybrid_mesh_3<GT> out;
  out.points() = mesh.points();
  out.patch_names() = mesh.patch_names();
  out.tetrahedra() = mesh.tetrahedra();
  out.tetrahedra().reserve(mesh.tetrahedra().size() + 2 * mesh.pyramids().size() + 3 * mesh.prisms().size());
  for(const auto& pyramid : mesh.pyramids())
    for(const auto& t : internal::split_pyramid(pyramid.vertices))
      out.add_tetrahedron(t[0], t[1], t[2], t[3], pyramid.region, pyramid.layer);
  for(const auto& prism : mesh.prisms())
    for(const auto& t : internal::split_prism(prism.vertices))
      out.add_tetrahedron(t[0], t[1], t[2], t[3], prism.region, prism.layer);
  out.boundary_triangles() = mesh.boundary_triangles();
  for(const auto& q : mesh.boundary_quadrilaterals())
    for(const auto& t : internal::split_quadrilateral(q.vertices))
      out.add_boundary_triangle(t[0], t[1], t[2], q.patch);
  return out;
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SPLIT_INTO_TETRAHEDRA_H
