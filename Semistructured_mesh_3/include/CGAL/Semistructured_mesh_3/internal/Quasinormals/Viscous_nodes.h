// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The nodes of the viscous patches: which surface vertices get a quasinormal,
// the viscous faces around them, and the local surface geometry the three
// normal stages share (corner angles, the model normal seen from a face).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_VISCOUS_NODES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_VISCOUS_NODES_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Brep/brep_edge_of_segment.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/viscous_patch_flags.h>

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

using internal::viscous_patch_flags; // Layer_stack/viscous_patch_flags.h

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
  std::vector<bool> is_inflated_face; // per face: the viscous patches' faces and the aprons'
  std::vector<bool> is_node;
  std::vector<int> mesh_vertex_of_brep_vertex; // -1 if the B-rep vertex has no mesh vertex

  /// `inflated`: per face, empty for the faces of the viscous patches.
  Viscous_surface(const Brep<K>& b, const Classified_surface_mesh<K>& s, std::vector<bool> viscous,
                  std::vector<bool> inflated = {})
    : brep(b), surface(s), is_viscous_patch(std::move(viscous)), is_inflated_face(std::move(inflated))
  {
    const Mesh& mesh = surface.mesh();
    if(mesh.has_garbage())
      throw Input_error("quasinormals: the surface mesh has removed elements; call collect_garbage() first");
    if(surface.patch_names().size() != is_viscous_patch.size())
      throw Input_error("quasinormals: the surface mesh has " + std::to_string(surface.patch_names().size()) +
                        " patches but the flags name " + std::to_string(is_viscous_patch.size()));
    is_node.assign(mesh.number_of_vertices(), false);
    const bool by_patch = is_inflated_face.empty();
    if(by_patch)
      is_inflated_face.assign(mesh.number_of_faces(), false);
    else if(is_inflated_face.size() != mesh.number_of_faces())
      throw Input_error("quasinormals: the inflated faces are flagged on another surface mesh");
    for(face_descriptor f : mesh.faces()) {
      const Patch_id p = surface.patch(f);
      if(p < 0 || std::size_t(p) >= is_viscous_patch.size())
        throw Input_error("quasinormals: face " + std::to_string(std::size_t(f)) + " has patch " +
                          std::to_string(p) + ", which has no name");
      if(by_patch)
        is_inflated_face[std::size_t(f)] = is_viscous_patch[std::size_t(p)];
      if(!is_inflated_face[std::size_t(f)])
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
  /// Whether face `f` carries a column (a viscous patch's face or an apron's).
  bool viscous(face_descriptor f) const { return is_inflated_face[std::size_t(f)]; }

  /// The inner angle of face `f` at its corner `target(h)` (h a halfedge of f), in radians.
  double corner_angle(halfedge_descriptor h) const
  {
    const Mesh& m = mesh();
    return CGAL::to_double(CGAL::approximate_angle(m.point(m.source(h)), m.point(m.target(h)),
                                                   m.point(m.target(m.next(h))))) *
           (CGAL_PI / 180);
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

  /// True iff the mesh edge of `h` runs along a B-rep edge (a patch boundary
  /// or a crease inside a patch, such as a sharp trailing edge).
  bool on_brep_edge(halfedge_descriptor h) const
  {
    const Mesh& m = mesh();
    return m.is_border(h) || m.is_border(m.opposite(h)) || surface.patch(m.face(h)) != surface.patch(m.face(m.opposite(h))) ||
           brep_edge_of_segment(brep, surface, m.source(h), m.target(h)) >= 0;
  }

  /// A side of the surface around a node: the viscous faces around it between
  /// two B-rep edges, with their angle-weighted inward model normal. The two
  /// sides of a knife edge inside one patch are two sides.
  struct Side
  {
    Patch_id patch = -1;
    Vector_3 normal_sum = Vector_3(0, 0, 0);
  };

  /// The sides around node `v`, and for each halfedge into `v` the side of its face (-1 if none).
  std::vector<Side> sides_around(vertex_descriptor v, std::vector<std::pair<halfedge_descriptor, int>>* side_of = nullptr) const
  {
    const Mesh& m = mesh();
    std::vector<halfedge_descriptor> fan; // halfedges into v, in order around it
    for(halfedge_descriptor h : CGAL::halfedges_around_target(m.halfedge(v), m))
      fan.push_back(h);
    const std::size_t n = fan.size();
    std::vector<int> side(n, -1);
    // start the walk just after a B-rep edge, so that a side is never cut in two
    std::size_t start = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(on_brep_edge(fan[i])) {
        start = i;
        break;
      }
    std::vector<Side> sides;
    int current = -1;
    for(std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (start + k) % n;
      const halfedge_descriptor h = fan[i];
      // face(h) lies between edge(h) and the next halfedge of the fan
      if(on_brep_edge(h))
        current = -1;
      if(m.is_border(h) || !viscous(m.face(h))) {
        current = -1;
        continue;
      }
      if(current < 0) {
        current = int(sides.size());
        sides.push_back(Side{surface.patch(m.face(h)), Vector_3(0, 0, 0)});
      }
      sides[std::size_t(current)].normal_sum = sides[std::size_t(current)].normal_sum + inward_normal_seen_from(h) * corner_angle(h);
      side[i] = current;
    }
    if(side_of)
      for(std::size_t i = 0; i < n; ++i)
        side_of->emplace_back(fan[i], side[i]);
    return sides;
  }
};

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_VISCOUS_NODES_H
