// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layer_stack: what inflate_layers() makes: the prism layers as a closed
// Hybrid_mesh_3 region, their top surface, and per node the normal, the
// number of layers, the thickness actually used and the junction constraint.
// Layer_spec: the heights and the number of the layers of a patch.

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
/// The layers on a patch: layer `k` (1 at the wall) is
/// `first_layer_height * growth_ratio^(k-1)` thick; there are
/// `number_of_layers` of them, or as many as make the total height closest
/// to `total_thickness`. A field left at 0 takes the value `inflate_layers()`
/// is given for all patches.
struct Layer_spec
{
  double first_layer_height = 0; ///< positive, or 0: the global one
  double growth_ratio = 0;       ///< in [1, 5], or 0: the global one
  int number_of_layers = 0;      ///< in [1, 1000], or 0: the global count (or `total_thickness`)
  double total_thickness = 0;    ///< positive, or 0: not set (not with `number_of_layers`)
};

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The defaults of `inflate_layers()`, which `make_semistructured_mesh_3()`
/// and `ssmesh` take too.
struct Layer_defaults
{
  static constexpr int number_of_layers = 10;
  static constexpr double growth_ratio = 1.2;
  /// The first layer's height, as a fraction of the B-rep's bounding-box diagonal.
  static constexpr double first_layer_height_fraction = 1e-3;
  /// The most of the free distance in front of a wall that its layers may fill.
  static constexpr double gap_fraction = 0.4;
};

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The prism layers grown on the viscous patches by `inflate_layers()`.
///
/// The *nodes* are the vertices of the viscous faces of the surface mesh, in
/// the order of their surface vertex index. Node `i` has a column of
/// `node_layers[i]` layers; `number_of_layers` is the largest of them. Vertex
/// `vertex(i, k)` of `mesh` is node `i` at layer `k` (0 on the wall); above
/// its column's top (`k > node_layers[i]`) it is the top vertex of the
/// column. The vertices are numbered layer after layer, each layer holding
/// the nodes whose column reaches it, in node order: where every node has
/// `number_of_layers` layers, `vertex(i, k)` is `k * number_of_nodes() + i`.
///
/// Where viscous patches with different numbers of layers meet, each node
/// takes the largest number of the patches around it, and the nodes of the
/// patch with fewer layers rise by one layer per ring of nodes toward it
/// (no node stands more than one layer above a neighbour), so every face of
/// a patch gets at least the patch's number of prisms and the faces far
/// from a patch with more layers exactly that number. A column whose nodes
/// have different numbers of layers collapses above the lowest one as in
/// `remove_invalid_prisms()` (the vertices of a node above its top are its
/// top vertex): its cells there are pyramids and tetrahedra, conforming
/// with their neighbours, and the top faces (each face's nodes at their
/// tops) form a closed surface with the topology of the wall.
///
/// `mesh` holds the cells (prisms, and pyramids and tetrahedra where the
/// columns' numbers of layers differ; region `Cell_region::boundary_layer`,
/// `layer` 1 at the wall; a prism's bottom triangle on the wall side) and a
/// closed boundary around them: the wall triangles with the patch of their
/// face, the top triangles in the patch `"layer_top"`, the side faces
/// (quadrilaterals, or triangles where a column collapses) on the patches
/// the layers slide on with that patch, and those of an open rim (a viscous
/// face edge with no face beyond it) in the patch `"layer_rim"`. Patch ids 0
/// to n-1 are those of the surface mesh.
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
struct Layer_stack
{
  using Vector_3 = typename GeomTraits::Vector_3;

  Hybrid_mesh_3<GeomTraits> mesh;
  /// The largest number of layers of a node.
  int number_of_layers = 0;
  /// Per node: the number of layers of its column, in [1, number_of_layers].
  std::vector<int> node_layers;
  /// Per patch id of the surface mesh: the number of layers asked for on the patch (0 if it is not inflated).
  std::vector<int> patch_number_of_layers;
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
  /// The surface face index of each column of cells (one per viscous face, and
  /// one per apron face: see `inflate_layers()`, option `flat_junction_angle`).
  std::vector<std::size_t> surface_face_of_column;
  /// The columns on faces of patches that are not inflated, the aprons past flat junctions.
  std::size_t number_of_apron_faces = 0;
  /// Nodes whose thickness the automatic field lowered.
  std::size_t number_of_thinned_nodes = 0;

  /// Per node and layer (`k * number_of_nodes() + i`, `k` up to `number_of_layers`): the vertex of `mesh`.
  std::vector<Vertex_index> vertex_of_node_layer;

  std::size_t number_of_nodes() const { return surface_vertex_of_node.size(); }
  /// Node `node` at layer `layer` (clamped to the node's top).
  Vertex_index vertex(std::size_t node, int layer) const
  {
    const std::size_t uniform = std::size_t(layer) * number_of_nodes() + node;
    return vertex_of_node_layer.empty() ? Vertex_index(uniform) : vertex_of_node_layer[uniform];
  }
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_LAYER_STACK_H
