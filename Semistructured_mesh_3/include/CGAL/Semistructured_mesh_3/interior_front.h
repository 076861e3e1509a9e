// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The front of the region to fill (stage 5 of the manual's pipeline page)
// and the boundary of the finished mesh: interior_front() before
// fill_with_tetrahedra(), replace_layer_tops() after it; surface_front() when
// there are no layers.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERIOR_FRONT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERIOR_FRONT_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Patch_triangles.h>
#include <CGAL/Semistructured_mesh_3/internal/Pipeline/check_interior_front.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The front that `fill_with_tetrahedra()` fills when there are layers, in the
/// numbering of `stack.mesh`, every triangle facing the region to fill: the
/// tops of the layers (reversed), the wall faces left bare and the triangles
/// of the patches that are not inflated (`retriangulate_patches()`).
/// `patch_names` (those of the surface mesh) name the patches in messages.
///
/// \throws Meshing_error unless the front is closed and manifold (every edge
///         used once in each direction, one fan of triangles per vertex); the
///         message names the edge or vertex, where it is and whose triangle it is.
template <class K>
std::vector<std::array<Vertex_index, 3>> interior_front(const Layer_stack<K>& stack, const Patch_triangles& patches,
                                                        const std::vector<std::string>& patch_names)
{
  std::vector<std::array<Vertex_index, 3>> front;
  front.reserve(stack.top_triangles.size() + patches.bare_wall_triangles.size() + patches.triangles.size());
  // the tops face into the layers seen from the interior: reversed, they point out of the region to fill
  for(const auto& t : stack.top_triangles)
    front.push_back({{t[0], t[2], t[1]}});
  const std::size_t tops = front.size();
  // the wall triangles no layer cell stands on (columns removed whole) face the interior directly
  front.insert(front.end(), patches.bare_wall_triangles.begin(), patches.bare_wall_triangles.end());
  const std::size_t walls = front.size();
  front.insert(front.end(), patches.triangles.begin(), patches.triangles.end());
  internal::Pipeline::check_interior_front(stack.mesh, front, [&](std::size_t t) {
    if(t < tops)
      return std::string("top of the layers");
    if(t < walls)
      return std::string("wall of a removed column");
    const Patch_id p = patches.patches[t - walls];
    return "patch " + (std::size_t(p) < patch_names.size() ? patch_names[std::size_t(p)] : std::to_string(p));
  });
  return front;
}

/// \ingroup PkgSemistructuredMesh3Layers
///
/// The front when there are no layers: the vertices of `surface` are appended
/// to `mesh` (empty before), its faces become `mesh`'s boundary triangles with
/// their patches, and are returned as the front (they face out of the domain,
/// as `fill_with_tetrahedra()` takes them).
template <class K>
std::vector<std::array<Vertex_index, 3>> surface_front(const Classified_surface_mesh<K>& surface, Hybrid_mesh_3<K>& mesh)
{
  if(mesh.number_of_vertices() != 0)
    throw Input_error("surface_front: the mesh must be empty, it has " + std::to_string(mesh.number_of_vertices()) +
                      " vertices");
  std::vector<std::array<Vertex_index, 3>> front;
  mesh.patch_names() = surface.patch_names();
  for(auto v : surface.mesh().vertices())
    mesh.add_vertex(surface.mesh().point(v));
  for(auto f : surface.mesh().faces()) {
    std::array<Vertex_index, 3> t;
    std::size_t k = 0;
    for(auto v : CGAL::vertices_around_face(surface.mesh().halfedge(f), surface.mesh()))
      t[k++] = Vertex_index(std::size_t(v));
    front.push_back(t);
    mesh.add_boundary_triangle(t[0], t[1], t[2], surface.patch(f));
  }
  return front;
}

/// \ingroup PkgSemistructuredMesh3Layers
///
/// After the fill of `interior_front()`: the tops of the layers (patch
/// `top_patch`) leave the boundary of `mesh`, the triangles of `patches` join
/// it on their patches, and the top patch is erased (the ids above it move
/// down by one).
template <class K>
void replace_layer_tops(Hybrid_mesh_3<K>& mesh, Patch_id top_patch, const Patch_triangles& patches)
{
  if(top_patch < 0 || std::size_t(top_patch) >= mesh.patch_names().size())
    throw Input_error("replace_layer_tops: the top patch " + std::to_string(top_patch) + " is no patch of the mesh");
  auto& triangles = mesh.boundary_triangles();
  triangles.erase(std::remove_if(triangles.begin(), triangles.end(),
                                 [&](const auto& t) { return t.patch == top_patch; }),
                  triangles.end());
  for(std::size_t t = 0; t < patches.triangles.size(); ++t)
    mesh.add_boundary_triangle(patches.triangles[t][0], patches.triangles[t][1], patches.triangles[t][2],
                               patches.patches[t]);
  for(std::size_t t = 0; t < patches.bare_wall_triangles.size(); ++t)
    mesh.add_boundary_triangle(patches.bare_wall_triangles[t][0], patches.bare_wall_triangles[t][1],
                               patches.bare_wall_triangles[t][2], patches.bare_wall_patches[t]);
  // the top patch goes: no face uses it any more
  mesh.patch_names().erase(mesh.patch_names().begin() + top_patch);
  for(auto& t : mesh.boundary_triangles())
    t.patch -= t.patch > top_patch;
  for(auto& q : mesh.boundary_quadrilaterals())
    q.patch -= q.patch > top_patch;
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERIOR_FRONT_H
