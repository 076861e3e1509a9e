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
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Quasinormals {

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
    const Vector_3 t = n - m * CGAL::to_double(n * m);
    // the in-plane part must keep a sensible length, else the direction is noise
    if(CGAL::to_double(t.squared_length()) < 1e-12)
      throw Meshing_error("inflation: the normal at the junction node " + describe_point(p) +
                          " is perpendicular to the patch '" + brep.surface(std::size_t(c.entity)).name +
                          "' it must slide on");
    return normalized(t);
  }
  const Vector_3 t = brep.tangent(std::size_t(c.entity), p);
  // which way along the edge: the side of the estimate, by an exact sign of n.t
  const CGAL::Angle a = CGAL::angle(n, t);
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
