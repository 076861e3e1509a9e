// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quasinormal_field: the inflation directions of the nodes of the viscous
// patches (paper section IV), with the junction constraint of each node that
// touches a patch that is not inflated.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_QUASINORMAL_FIELD_H
#define CGAL_SEMISTRUCTURED_MESH_3_QUASINORMAL_FIELD_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
/// What a node of the viscous patches must stay on while the layers grow.
enum class Junction_kind : int {
  none = 0,    ///< every face around the node is inflated: the node moves freely along its normal
  surface = 1, ///< the node touches one patch that is not inflated: it slides on that B-rep surface
  edge = 2     ///< the node touches two patches that are not inflated: it slides along their common B-rep edge
};

/// \ingroup PkgSemistructuredMesh3Layers
/// The junction constraint of a node: the kind and the index of the B-rep
/// surface or edge (in `Brep::surfaces()` or `Brep::edges()`), -1 for `none`.
struct Junction_constraint
{
  Junction_kind kind = Junction_kind::none;
  int entity = -1;
  /// Where the viscous faces and a fixed patch meet flat or convex (a flat
  /// plate's leading edge on the symmetry plane ahead of it), projecting the
  /// wall normal onto the patch leaves nothing: the node slides this way
  /// instead (a `surface` junction: projected on the patch; an `edge`
  /// junction: the way along the edge), away from the viscous faces (unit
  /// vector). Zero where every junction is concave and the projected normal
  /// climbs the patch.
  std::array<double, 3> slide_direction{{0, 0, 0}};
};

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The quasinormals of the viscous patches of a `Classified_surface_mesh`,
/// indexed by surface vertex index (`std::size_t(v)`); vertices on no viscous
/// face have `is_node[v] == false` and a zero normal.
///
/// Normals are unit vectors pointing into the domain (the faces of the
/// surface mesh are oriented out of it). A junction node's normal is tangent
/// to its constraint (`constraints[v]`).
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
struct Quasinormal_field
{
  using Vector_3 = typename GeomTraits::Vector_3;

  std::vector<Vector_3> normals;                 ///< unit normal per surface vertex (zero if not a node)
  std::vector<Junction_constraint> constraints;  ///< per surface vertex
  std::vector<bool> is_node;                     ///< the vertex lies on an inflated face
  std::vector<bool> is_viscous_patch;            ///< per patch id of the surface mesh
  /// Per face of the surface mesh: it carries a column of layers (the faces of
  /// the viscous patches, and those of the aprons `inflate_layers()` lays past
  /// flat junctions); empty: the faces of the viscous patches.
  std::vector<bool> is_inflated_face;
  std::size_t number_of_nodes = 0;
  std::size_t number_of_junction_nodes = 0;
  /// The largest angle (degrees) between the normals of two nodes joined by
  /// an edge of a viscous face: a measure of smoothness.
  double max_neighbor_angle = 0;
  /// Nodes whose normal does not point to the domain side of every viscous
  /// face around them (decided by `CGAL::orientation`); such a node makes an
  /// inverted first prism whatever its height.
  std::size_t number_of_invisible_normals = 0;
  /// Nodes whose smooth normal was moved to make a margin with the flat faces around them.
  std::size_t number_of_corrected_normals = 0;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_QUASINORMAL_FIELD_H
