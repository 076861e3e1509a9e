// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The nodes of the viscous patches: which surface vertices get a quasinormal,
// the viscous faces around them, and the local surface geometry the three
// normal stages share (corner angles, the model normal seen from a face).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_VISCOUS_NODES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_VISCOUS_NODES_H

#include <CGAL/Semistructured_mesh_3/internal/describe_point.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

/// Unit vector, or zero if `v` is zero.
template <class Vector_3>
Vector_3 normalized(const Vector_3& v)
{
  const double length = std::sqrt(CGAL::to_double(v.squared_length()));
  return length > 0 ? v / length : v;
}

/// Patch flags from names; every name must be a patch of `names`.
inline std::vector<bool> viscous_patch_flags(const std::vector<std::string>& names,
                                             const std::vector<std::string>& viscous, const char* function)
{
  std::vector<bool> flags(names.size(), false);
  for(const std::string& v : viscous) {
    const auto found = std::find(names.begin(), names.end(), v);
    if(found == names.end()) {
      std::string known;
      for(const std::string& n : names)
        known += (known.empty() ? "" : ", ") + n;
      throw Input_error(std::string(function) + ": viscous patch '" + v + "' does not exist (patches: " + known +
                        ")");
    }
    flags[std::size_t(found - names.begin())] = true;
  }
  return flags;
}

/// The geometry shared by the normal stages.
template <class K>
struct Viscous_surface
{
  using Mesh = typename Classified_surface_mesh<K>::Mesh;
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using face_descriptor = typename Mesh::Face_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;

  const Brep<K>& brep;
  const Classified_surface_mesh<K>& surface;
  std::vector<bool> is_viscous_patch;
  std::vector<bool> is_node;
  std::vector<int> mesh_vertex_of_brep_vertex; // -1 if the B-rep vertex has no mesh vertex

  Viscous_surface(const Brep<K>& b, const Classified_surface_mesh<K>& s, std::vector<bool> viscous)
    : brep(b), surface(s), is_viscous_patch(std::move(viscous))
  {
    const Mesh& mesh = surface.mesh();
    if(mesh.has_garbage())
      throw Input_error("quasinormals: the surface mesh has removed elements; call collect_garbage() first");
    if(surface.patch_names().size() != is_viscous_patch.size())
      throw Input_error("quasinormals: the surface mesh has " + std::to_string(surface.patch_names().size()) +
                        " patches but the flags name " + std::to_string(is_viscous_patch.size()));
    is_node.assign(mesh.number_of_vertices(), false);
    for(face_descriptor f : mesh.faces()) {
      const Patch_id p = surface.patch(f);
      if(p < 0 || std::size_t(p) >= is_viscous_patch.size())
        throw Input_error("quasinormals: face " + std::to_string(std::size_t(f)) + " has patch " +
                          std::to_string(p) + ", which has no name");
      if(!is_viscous_patch[std::size_t(p)])
        continue;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        is_node[std::size_t(mesh.target(h))] = true;
    }
    mesh_vertex_of_brep_vertex.assign(brep.number_of_vertices(), -1);
    for(vertex_descriptor v : mesh.vertices()) {
      const int entity = surface.entity(v);
      const int dimension = surface.dimension(v);
      if(entity < 0 || (dimension == 0 && std::size_t(entity) >= brep.number_of_vertices()) ||
         (dimension == 1 && std::size_t(entity) >= brep.number_of_edges()) ||
         (dimension == 2 && std::size_t(entity) >= brep.number_of_surfaces()) || dimension < 0 || dimension > 2)
        throw Input_error("quasinormals: surface vertex " + std::to_string(std::size_t(v)) +
                          " is not classified on an entity of the B-rep (dimension " + std::to_string(dimension) +
                          ", entity " + std::to_string(entity) + ")");
      if(dimension == 0)
        mesh_vertex_of_brep_vertex[std::size_t(entity)] = int(std::size_t(v));
    }
  }

  const Mesh& mesh() const { return surface.mesh(); }
  const Point_3& point(vertex_descriptor v) const { return surface.mesh().point(v); }
  static vertex_descriptor vertex(std::size_t i) { return vertex_descriptor(typename Mesh::size_type(i)); }
  bool viscous(face_descriptor f) const { return is_viscous_patch[std::size_t(surface.patch(f))]; }

  /// The inner angle of face `f` at its corner `target(h)` (h a halfedge of f).
  double corner_angle(halfedge_descriptor h) const
  {
    const Mesh& m = mesh();
    const Point_3& p = m.point(m.target(h));
    const Vector_3 a = m.point(m.source(h)) - p, b = m.point(m.target(m.next(h))) - p;
    const double la = std::sqrt(CGAL::to_double(a.squared_length())), lb = std::sqrt(CGAL::to_double(b.squared_length()));
    const double c = CGAL::to_double(a * b) / (la * lb);
    return std::acos((std::max)(-1.0, (std::min)(1.0, c)));
  }

  /// The model normal, into the domain, of the surface of face `f` next to
  /// its corner `target(h)`: sampled a little inside the face, so that a
  /// node on an edge sees the side of this face and not the other one.
  Vector_3 inward_normal_seen_from(halfedge_descriptor h) const
  {
    const Mesh& m = mesh();
    const Point_3& p = m.point(m.target(h));
    const Point_3 centroid = CGAL::centroid(m.point(m.source(h)), p, m.point(m.target(m.next(h))));
    const Point_3 sample = p + (centroid - p) * 0.05;
    return -brep.normal(std::size_t(surface.patch(m.face(h))), sample);
  }
};

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_VISCOUS_NODES_H
