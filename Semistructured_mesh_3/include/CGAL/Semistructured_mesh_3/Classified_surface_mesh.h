// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Classified_surface_mesh: the conforming surface triangulation of all the
// patches of a B-rep, made by `mesh_surface()`, in which every vertex knows
// the B-rep vertex, edge or surface it lies on and every face its patch. The
// next stages (quasinormals, inflation) read exactly this.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_CLASSIFIED_SURFACE_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_CLASSIFIED_SURFACE_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Surface_mesh.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
/// The kind of B-rep entity a surface mesh vertex lies on (its dimension).
enum class Brep_dimension : int {
  vertex = 0,  ///< on a B-rep vertex (a corner): the mesh vertex is that point
  edge = 1,    ///< on a B-rep edge, in the inside of its polyline
  surface = 2  ///< inside a B-rep surface
};

/// \ingroup PkgSemistructuredMesh3Brep
///
/// A triangle `CGAL::Surface_mesh` on a `Brep`, with three property maps:
/// - `"v:brep_dimension"` (`int`): 0, 1 or 2, the dimension of the B-rep entity
///   the vertex lies on (see `Brep_dimension`);
/// - `"v:brep_entity"` (`int`): the index of that entity in `Brep::vertices()`,
///   `Brep::edges()` or `Brep::surfaces()`;
/// - `"f:patch"` (`Patch_id`): the patch of the face, which is the index of
///   its B-rep surface; `patch_names()` are the surface names.
///
/// Faces are oriented like the input: normals out of the domain. The maps are
/// ordinary Surface_mesh property maps, so PMP and BGL functions can be used
/// on `mesh()` directly (a vertex added later has dimension 2 and entity -1
/// until classified).
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Classified_surface_mesh
{
public:
  using Geom_traits = GeomTraits;
  using Point_3 = typename GeomTraits::Point_3;
  using Mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using face_descriptor = typename Mesh::Face_index;
  using Dimension_map = typename Mesh::template Property_map<vertex_descriptor, int>;
  using Entity_map = typename Mesh::template Property_map<vertex_descriptor, int>;
  using Patch_map = typename Mesh::template Property_map<face_descriptor, Patch_id>;

  Classified_surface_mesh() { add_maps(); }
  Classified_surface_mesh(const Classified_surface_mesh& other) : mesh_(other.mesh_), patch_names_(other.patch_names_)
  {
    add_maps();
  }
  Classified_surface_mesh& operator=(const Classified_surface_mesh& other)
  {
    mesh_ = other.mesh_;
    patch_names_ = other.patch_names_;
    add_maps();
    return *this;
  }
  Classified_surface_mesh(Classified_surface_mesh&& other) noexcept
    : mesh_(std::move(other.mesh_)), patch_names_(std::move(other.patch_names_))
  {
    add_maps();
  }
  Classified_surface_mesh& operator=(Classified_surface_mesh&& other) noexcept
  {
    mesh_ = std::move(other.mesh_);
    patch_names_ = std::move(other.patch_names_);
    add_maps();
    return *this;
  }

  Mesh& mesh() { return mesh_; }
  const Mesh& mesh() const { return mesh_; }

  Dimension_map dimension_map() const { return dimension_; }
  Entity_map entity_map() const { return entity_; }
  Patch_map patch_map() const { return patch_; }

  /// The dimension of the B-rep entity `v` lies on (0 vertex, 1 edge, 2 surface).
  int dimension(vertex_descriptor v) const { return get(dimension_, v); }
  Brep_dimension brep_dimension(vertex_descriptor v) const { return Brep_dimension(get(dimension_, v)); }
  /// The index of that entity.
  int entity(vertex_descriptor v) const { return get(entity_, v); }
  Patch_id patch(face_descriptor f) const { return get(patch_, f); }

  void classify(vertex_descriptor v, Brep_dimension dimension, int entity)
  {
    put(dimension_, v, int(dimension));
    put(entity_, v, entity);
  }

  const std::vector<std::string>& patch_names() const { return patch_names_; }
  std::vector<std::string>& patch_names() { return patch_names_; }

  std::size_t number_of_vertices() const { return mesh_.number_of_vertices(); }
  std::size_t number_of_faces() const { return mesh_.number_of_faces(); }

private:
  void add_maps()
  {
    dimension_ = mesh_.template add_property_map<vertex_descriptor, int>("v:brep_dimension", 2).first;
    entity_ = mesh_.template add_property_map<vertex_descriptor, int>("v:brep_entity", -1).first;
    patch_ = mesh_.template add_property_map<face_descriptor, Patch_id>("f:patch", 0).first;
  }

  Mesh mesh_;
  std::vector<std::string> patch_names_;
  Dimension_map dimension_;
  Entity_map entity_;
  Patch_map patch_;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_CLASSIFIED_SURFACE_MESH_H
