// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tagged_surface_mesh: a triangle surface whose faces carry a named patch.
// It is what the readers and the geometry gallery produce, and what the B-rep
// is built from.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_TAGGED_SURFACE_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_TAGGED_SURFACE_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Exact_surface_geometry.h>
#include <CGAL/Surface_mesh.h>

#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// A `CGAL::Surface_mesh` of triangles with a patch id per face (the face
/// property `"f:patch"`) and the patch names. Faces are oriented with their
/// normal pointing out of the domain to be meshed.
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Tagged_surface_mesh
{
public:
  using Geom_traits = GeomTraits;
  using Point_3 = typename GeomTraits::Point_3;
  using Mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using face_descriptor = typename Mesh::Face_index;
  using Patch_map = typename Mesh::template Property_map<face_descriptor, Patch_id>;

  Tagged_surface_mesh() { patch_map(); }

  Mesh& mesh() { return mesh_; }
  const Mesh& mesh() const { return mesh_; }

  /// The patch of every face (created with patch 0 if missing).
  Patch_map patch_map() { return mesh_.template add_property_map<face_descriptor, Patch_id>("f:patch", 0).first; }
  Patch_map patch_map() const
  {
    auto found = mesh_.template property_map<face_descriptor, Patch_id>("f:patch");
    if(!found.second)
      throw Error("Tagged_surface_mesh: the face property f:patch is missing");
    return found.first;
  }

  Patch_id patch(face_descriptor f) const { return get(patch_map(), f); }

  /// Adds a patch named `name` and returns its id; an existing name returns the existing id.
  Patch_id add_patch(const std::string& name)
  {
    return Semistructured_mesh_3::internal::add_patch_name(patch_names_, name);
  }

  /// The id of the patch named `name`, or -1.
  Patch_id find_patch(const std::string& name) const
  {
    return Semistructured_mesh_3::internal::find_patch_name(patch_names_, name);
  }

  const std::vector<std::string>& patch_names() const { return patch_names_; }
  std::vector<std::string>& patch_names() { return patch_names_; }

  vertex_descriptor add_vertex(const Point_3& p) { return mesh_.add_vertex(p); }

  /// Adds the triangle `(a,b,c)` on patch `patch`; throws `Input_error` if it
  /// would make the surface non-manifold (Surface_mesh refuses such a face).
  face_descriptor add_face(vertex_descriptor a, vertex_descriptor b, vertex_descriptor c, Patch_id patch)
  {
    const face_descriptor f = mesh_.add_face(a, b, c);
    if(f == Mesh::null_face())
      throw Input_error("Tagged_surface_mesh: triangle (" + std::to_string(std::size_t(a)) + ", " +
                        std::to_string(std::size_t(b)) + ", " + std::to_string(std::size_t(c)) +
                        ") of patch " + std::to_string(patch) + " would make the surface non-manifold");
    put(patch_map(), f, patch);
    return f;
  }

  std::size_t number_of_faces() const { return mesh_.number_of_faces(); }
  std::size_t number_of_patches() const { return patch_names_.size(); }

  /// The exact surfaces and curves the triangles approximate (face `f`
  /// approximates the surface of triangle `std::size_t(f)`), or null: a CAD
  /// file read by `IO::read_cad()` has them. Whoever moves the vertices or
  /// renumbers the faces of `mesh()` must reset it.
  const std::shared_ptr<const Exact_surface_geometry>& exact_geometry() const { return exact_geometry_; }
  void set_exact_geometry(std::shared_ptr<const Exact_surface_geometry> geometry)
  {
    exact_geometry_ = std::move(geometry);
  }

private:
  Mesh mesh_;
  std::vector<std::string> patch_names_;
  std::shared_ptr<const Exact_surface_geometry> exact_geometry_;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_TAGGED_SURFACE_MESH_H
