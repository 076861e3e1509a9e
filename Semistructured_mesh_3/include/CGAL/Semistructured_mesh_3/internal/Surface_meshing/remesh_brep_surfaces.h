// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface meshing by PMP isotropic remeshing of the reference mesh, the
// B-rep edges constrained (split and collapsed along their polylines, never
// flipped), the B-rep vertices fixed, interior vertices projected onto their
// B-rep surface. CGAL 5.5 remeshes at one length per call, so per-patch
// lengths are done patch group by patch group, finest first: the vertices
// shared with the groups already remeshed are fixed, which makes the
// meshes of neighbouring patches conform along their common edges.
// Remeshing edits the reference mesh itself, so the result is watertight and
// manifold like the reference.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_REMESH_BREP_SURFACES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_REMESH_BREP_SURFACES_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/surface_sizing.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/trace_brep_edges.h>

#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <set>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Projects an interior vertex moved by remeshing onto the B-rep sheet of its
/// faces (not merely its surface: the two sides of a thin wall are one
/// surface, and the closest point of the surface may lie on the other side).
template <class K>
struct Project_on_brep_sheet
{
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
  const Brep<K>* brep;
  const Mesh* mesh;
  typename Mesh::template Property_map<typename Mesh::Face_index, std::size_t> sheets;

  typename K::Point_3 operator()(typename Mesh::Vertex_index v) const
  {
    auto h = mesh->halfedge(v);
    if(mesh->is_border(h))
      h = mesh->opposite(h);
    return brep->closest_point_on_sheet(get(sheets, mesh->face(h)), mesh->point(v));
  }
};

template <class K>
Classified_surface_mesh<K> remesh_brep_surfaces(const Brep<K>& brep, const std::vector<double>& surface_lengths,
                                                unsigned int number_of_iterations)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = typename Classified_surface_mesh<K>::Mesh;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using edge_descriptor = typename Mesh::Edge_index;
  using face_descriptor = typename Mesh::Face_index;

  Classified_surface_mesh<K> out;
  for(const auto& s : brep.surfaces())
    out.patch_names().push_back(s.name);
  Mesh& mesh = out.mesh();
  const auto& reference = brep.reference_mesh();
  const auto reference_patches = reference.template property_map<face_descriptor, Patch_id>("f:patch").first;
  // Copy the connectivity and points only: the reference's own property maps stay behind.
  for(auto v : reference.vertices())
    mesh.add_vertex(reference.point(v));
  auto patches = out.patch_map();
  // Remeshing works sheet by sheet (its patches are the B-rep sheets), so that
  // no vertex is projected across a thin wall; the faces get their surface after.
  auto sheets = mesh.template add_property_map<face_descriptor, std::size_t>("f:ssm3_sheet", 0).first;
  for(auto f : reference.faces()) {
    std::vector<vertex_descriptor> vs;
    for(auto v : CGAL::vertices_around_face(reference.halfedge(f), reference))
      vs.push_back(vertex_descriptor(std::size_t(v)));
    const face_descriptor g = mesh.add_face(vs);
    put(patches, g, get(reference_patches, f));
    put(sheets, g, brep.sheet_of_reference_face(f));
  }

  auto is_constrained = mesh.template add_property_map<edge_descriptor, bool>("e:ssm3_constrained", false).first;
  auto is_fixed = mesh.template add_property_map<vertex_descriptor, bool>("v:ssm3_fixed", false).first;
  auto corner = mesh.template add_property_map<vertex_descriptor, int>("v:ssm3_corner", -1).first;
  for(auto e : reference.edges())
    if(brep.reference_edge_entity(e) >= 0)
      put(is_constrained, edge_descriptor(std::size_t(e)), true);
  for(std::size_t i = 0; i < brep.number_of_vertices(); ++i) {
    const vertex_descriptor v(std::size_t(brep.vertex(i).reference_vertex));
    put(is_fixed, v, true);
    put(corner, v, int(i));
  }
  // A loop without B-rep vertex keeps three fixed points, so that remeshing
  // cannot shrink it below a triangle.
  for(const auto& e : brep.edges())
    if(e.start_vertex < 0) {
      const std::size_t n = e.reference_vertices.size() - 1;
      for(std::size_t k = 0; k < 3; ++k)
        put(is_fixed, vertex_descriptor(std::size_t(e.reference_vertices[(k * n) / 3])), true);
    }

  std::set<double> lengths(surface_lengths.begin(), surface_lengths.end());
  const Project_on_brep_sheet<K> project{&brep, &mesh, sheets};
  const auto length_of = [&](face_descriptor f) { return surface_lengths[brep.surface_of_sheet(get(sheets, f))]; };
  for(double length : lengths) { // finest group first
    std::vector<face_descriptor> faces;
    for(auto f : mesh.faces())
      if(length_of(f) == length)
        faces.push_back(f);
    PMP::isotropic_remeshing(faces, length, mesh,
                             CGAL::parameters::number_of_iterations(number_of_iterations)
                               .edge_is_constrained_map(is_constrained)
                               .vertex_is_constrained_map(is_fixed)
                               .face_patch_map(sheets)
                               .relax_constraints(true)
                               .projection_functor(project));
    // Freeze what this group made along its border with the groups still to come.
    for(auto f : mesh.faces())
      if(length_of(f) == length)
        for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          put(is_fixed, v, true);
  }
  for(auto f : mesh.faces())
    put(patches, f, Patch_id(brep.surface_of_sheet(get(sheets, f))));
  mesh.remove_property_map(sheets);
  mesh.collect_garbage();
  // collect_garbage keeps the property maps, re-indexed with the elements.
  classify_by_feature_chains(
    brep, out, [&](edge_descriptor e) { return get(is_constrained, e); }, [&](vertex_descriptor v) { return get(corner, v); });
  mesh.remove_property_map(is_constrained);
  mesh.remove_property_map(is_fixed);
  mesh.remove_property_map(corner);
  project_on_brep(brep, out);
  return out;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_REMESH_BREP_SURFACES_H
