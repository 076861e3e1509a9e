// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Junctions with patches that are not inflated (paper end of section IV): a
// node touching one such patch slides on it, a node touching two slides along
// their common B-rep edge. Its normal is made tangent to that entity, and
// every layer node is snapped back onto it.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_JUNCTION_CONSTRAINTS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_JUNCTION_CONSTRAINTS_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Quasinormals/Viscous_nodes.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

/// For a node on the border of the viscous faces: if along one of its border
/// edges the fixed patch continues the viscous face flat or bends away from
/// the domain (exact orientation of the patch face's far vertex against the
/// viscous face), the mean direction, on the patch faces, perpendicular to
/// those edges and away from them; zero if every border edge is concave.
template <class K>
std::array<double, 3> slide_direction_if_not_concave(const Viscous_surface<K>& vs,
                                                     typename Viscous_surface<K>::vertex_descriptor v)
{
  using Vector_3 = typename K::Vector_3;
  const auto& mesh = vs.mesh();
  Vector_3 sum = CGAL::NULL_VECTOR;
  bool concave_only = true;
  for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
    const auto g = mesh.opposite(h);
    const auto f = mesh.face(h), fo = mesh.face(g);
    if(f == mesh.null_face() || fo == mesh.null_face() || vs.viscous(f) == vs.viscous(fo))
      continue;
    const auto viscous_h = vs.viscous(f) ? h : g;    // on the viscous face
    const auto fixed_h = vs.viscous(f) ? g : h;      // on the fixed patch's face
    const auto& a = mesh.point(mesh.source(viscous_h));
    const auto& b = mesh.point(mesh.target(viscous_h));
    const auto& c = mesh.point(mesh.target(mesh.next(viscous_h)));
    const auto& q = mesh.point(mesh.target(mesh.next(fixed_h)));
    // faces are oriented out of the domain: q on the negative side rises into it
    if(CGAL::orientation(a, b, c, q) != CGAL::NEGATIVE)
      concave_only = false;
    const Vector_3 edge = b - a, to_q = q - a;
    const double l2 = CGAL::to_double(edge.squared_length());
    if(l2 > 0)
      sum = sum + normalized(to_q - edge * (CGAL::to_double(to_q * edge) / l2));
  }
  if(concave_only)
    return {{0, 0, 0}};
  const Vector_3 d = normalized(sum);
  return {{CGAL::to_double(d.x()), CGAL::to_double(d.y()), CGAL::to_double(d.z())}};
}

/// The constraint of each node (indexed by surface vertex).
template <class K>
std::vector<Junction_constraint> find_junction_constraints(const Viscous_surface<K>& vs)
{
  const auto& mesh = vs.mesh();
  std::vector<Junction_constraint> constraints(mesh.number_of_vertices());
  for(auto v : mesh.vertices()) {
    if(!vs.is_node[std::size_t(v)])
      continue;
    std::vector<Patch_id> fixed_patches;
    for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      if(f == mesh.null_face() || vs.viscous(f))
        continue;
      const Patch_id p = vs.surface.patch(f);
      if(std::find(fixed_patches.begin(), fixed_patches.end(), p) == fixed_patches.end())
        fixed_patches.push_back(p);
    }
    std::sort(fixed_patches.begin(), fixed_patches.end());
    Junction_constraint& c = constraints[std::size_t(v)];
    if(fixed_patches.empty())
      continue;
    if(fixed_patches.size() == 1) {
      c.kind = Junction_kind::surface;
      c.entity = fixed_patches[0];
      c.slide_direction = slide_direction_if_not_concave(vs, v);
      continue;
    }
    const auto& names = vs.surface.patch_names();
    std::string list;
    for(Patch_id p : fixed_patches)
      list += (list.empty() ? "" : ", ") + names[std::size_t(p)];
    if(fixed_patches.size() == 2 && vs.surface.dimension(v) == 0) {
      const auto& brep_vertex = vs.brep.vertex(std::size_t(vs.surface.entity(v)));
      for(std::size_t e : brep_vertex.edges) {
        auto s = vs.brep.edge(e).surfaces;
        std::sort(s.begin(), s.end());
        if(s[0] == fixed_patches[0] && s[1] == fixed_patches[1]) {
          c.kind = Junction_kind::edge;
          c.entity = int(e);
          c.slide_direction = slide_direction_if_not_concave(vs, v);
          break;
        }
      }
      if(c.kind == Junction_kind::edge)
        continue;
    }
    throw Meshing_error("inflation: the viscous node at " + describe_point(vs.point(v)) +
                        " touches the patches " + list +
                        ", which are not inflated and meet in no B-rep edge there: it has nowhere to slide");
  }
  return constraints;
}

/// `n` made tangent to the constraint of a node at `p`; throws if that leaves nothing.
template <class K>
typename K::Vector_3 constrain_normal(const Brep<K>& brep, const Junction_constraint& c, const typename K::Point_3& p,
                                      const typename K::Vector_3& n)
{
  using Vector_3 = typename K::Vector_3;
  if(c.kind == Junction_kind::none)
    return n;
  if(c.kind == Junction_kind::surface) {
    const Vector_3 m = brep.normal(std::size_t(c.entity), p);
    const Vector_3 slide(c.slide_direction[0], c.slide_direction[1], c.slide_direction[2]);
    const Vector_3 d = slide == CGAL::NULL_VECTOR ? n : slide;
    const Vector_3 t = d - m * CGAL::to_double(d * m);
    // the in-plane part must keep a sensible length, else the direction is noise
    if(CGAL::to_double(t.squared_length()) < 1e-12)
      throw Meshing_error("inflation: the normal at the junction node " + describe_point(p) +
                          " is perpendicular to the patch '" + brep.surface(std::size_t(c.entity)).name +
                          "' it must slide on");
    return normalized(t);
  }
  const Vector_3 t = brep.tangent(std::size_t(c.entity), p);
  // which way along the edge: the side of the estimate (or of the slide
  // direction where a patch continues the wall flat), by an exact sign of n.t
  const Vector_3 slide(c.slide_direction[0], c.slide_direction[1], c.slide_direction[2]);
  const CGAL::Angle a = CGAL::angle(slide == CGAL::NULL_VECTOR ? n : slide, t);
  if(a == CGAL::RIGHT)
    throw Meshing_error("inflation: the normal at the junction node " + describe_point(p) +
                        " is perpendicular to the B-rep edge it must slide along");
  return a == CGAL::ACUTE ? t : -t;
}

} // namespace Quasinormals
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_QUASINORMALS_JUNCTION_CONSTRAINTS_H
