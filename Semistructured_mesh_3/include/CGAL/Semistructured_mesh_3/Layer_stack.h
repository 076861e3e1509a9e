// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layer_stack: what inflate_layers() makes: the prism layers as a closed
// Hybrid_mesh_3 region, their top surface, and per node the normal, the
// thickness actually used and the junction constraint. Layer_spec: the
// heights of the layers of a patch.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_LAYER_STACK_H
#define CGAL_SEMISTRUCTURED_MESH_3_LAYER_STACK_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
/// The heights of the layers on a patch: layer `k` (1 at the wall) is
/// `first_layer_height * growth_ratio^(k-1)` thick.
struct Layer_spec
{
  double first_layer_height = 0; ///< positive
  double growth_ratio = 1.2;     ///< in [1, 5]
};

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The prism layers grown on the viscous patches by `inflate_layers()`.
///
/// The *nodes* are the vertices of the viscous faces of the surface mesh, in
/// the order of their surface vertex index. Vertex `vertex(i, k)` of `mesh`
/// is node `i` at layer `k` (0 on the wall, `number_of_layers` on the top):
/// the vertices are numbered layer after layer, `k * number_of_nodes() + i`.
///
/// `mesh` holds the prisms (region `Cell_region::boundary_layer`, `layer` 1
/// at the wall; bottom triangle on the wall side) and a closed boundary
/// around them: the wall triangles with the patch of their face, the top
/// triangles in the patch `"layer_top"`, the side quadrilaterals on the
/// patches the layers slide on with that patch, and the side quadrilaterals
/// of an open rim (a viscous face edge with no face beyond it) in the patch
/// `"layer_rim"`. Patch ids 0 to n-1 are those of the surface mesh.
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
struct Layer_stack
{
  using Vector_3 = typename GeomTraits::Vector_3;

  Hybrid_mesh_3<GeomTraits> mesh;
  int number_of_layers = 0;
  /// The surface vertex index (`std::size_t` of the `Surface_mesh` vertex) of each node.
  std::vector<std::size_t> surface_vertex_of_node;
  /// The node of each surface vertex, or -1 where it is no node.
  std::vector<long> node_of_surface_vertex;
  std::vector<Vector_3> normals;                 ///< per node, unit, into the domain
  std::vector<double> thickness;                 ///< per node: the sum of its layer heights
  std::vector<double> nominal_thickness;         ///< per node: the same before the thickness field
  std::vector<Junction_constraint> junctions;    ///< per node
  /// The top surface, oriented out of the prism region (into the rest of the domain).
  std::vector<std::array<Vertex_index, 3>> top_triangles;
  Patch_id top_patch = -1;
  /// The surface face index of each prism column (one per viscous face, `number_of_layers` prisms each).
  std::vector<std::size_t> surface_face_of_column;
  /// Nodes whose thickness the automatic field lowered.
  std::size_t number_of_thinned_nodes = 0;

  std::size_t number_of_nodes() const { return surface_vertex_of_node.size(); }
  Vertex_index vertex(std::size_t node, int layer) const
  {
    return Vertex_index(std::size_t(layer) * number_of_nodes() + node);
  }
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_LAYER_STACK_H
