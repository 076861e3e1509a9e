// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Aprons at flat junctions (beyond the paper; the manual's layers page,
// "Junctions"). Where a viscous patch continues flat into a patch that is not
// inflated (a flat plate's leading edge on the symmetry plane ahead of it, a
// wall whose other half is an inviscid wall), sliding the junction nodes on
// that patch lays their columns flat on it: the prisms of the wall faces at
// the junction turn through 90 degrees and the checks remove them. Instead
// the layers continue past the junction over an apron of that patch's faces,
// up to where the patch meets another one at an angle, their thickness
// tapering from the wall's to a quarter of it over a few stack thicknesses;
// only the apron's outer nodes slide, up the patch it meets. Every face of
// the viscous patch keeps its whole stack, and the apron's columns stand on
// faces that keep their patch.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_FLAT_JUNCTION_APRONS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_FLAT_JUNCTION_APRONS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Brep/brep_edge_of_segment.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Vector_3d.h>

#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

/// The faces that carry columns: the viscous patches' and the aprons'.
struct Inflated_faces
{
  std::vector<bool> inflated;          ///< per surface face
  std::vector<Patch_id> layer_patch;   ///< per surface face: the viscous patch whose layer spec it takes (-1: none)
  std::vector<double> taper;           ///< per surface vertex: the apron's factor on the thickness (1 elsewhere)
  std::size_t number_of_apron_faces = 0;
};

/// The least fraction of the wall's thickness an apron keeps, from
/// `apron_taper_in_thicknesses` stack thicknesses away from the junction on.
constexpr double apron_floor_fraction = 0.25;
/// The taper's length in stack thicknesses: its slope stays below the
/// thickness field's gradient limit (0.2), which would otherwise thin the wall.
constexpr double apron_taper_in_thicknesses = 6;

/// The faces of the viscous patches (`viscous`, per patch id) and the aprons:
/// where a viscous patch and a patch that is not inflated meet along a B-rep
/// edge whose two surfaces' normals are at most `flat_angle` degrees apart
/// all along it (0: no aprons; the model's normals at the midpoints of its
/// mesh edges, not the faces', which differ by the tessellation on a coarse
/// curved wall; all along, so that an apron never starts or ends in the middle
/// of a junction, as it would where a leaning cylinder meets a wall), the
/// faces of that patch reached from there across edges on no B-rep edge (no
/// crease), unless they reach the node of another junction (then none). The
/// apron ends where its patch meets another one at an angle (its outer nodes
/// slide up that patch, as at any junction): it cannot end inside its own
/// patch, whose flat continuation would make its outer prisms flat, so an
/// apron that would meet another junction is no apron at all. Its
/// thickness falls linearly with the distance from the junction (along the
/// mesh edges) from the wall's (`patch_thickness`, per patch id) to
/// `apron_floor_fraction` of it, over `apron_taper_in_thicknesses` of it.
template <class K>
Inflated_faces find_inflated_faces(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                                   const std::vector<bool>& viscous, const std::vector<double>& patch_thickness,
                                   double flat_angle)
{
  using Mesh = typename Classified_surface_mesh<K>::Mesh;
  using face_descriptor = typename Mesh::Face_index;
  using vertex_descriptor = typename Mesh::Vertex_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;
  const Mesh& mesh = surface.mesh();
  Inflated_faces out;
  out.inflated.assign(mesh.number_of_faces(), false);
  out.layer_patch.assign(mesh.number_of_faces(), -1);
  out.taper.assign(mesh.number_of_vertices(), 1.0);
  std::vector<bool> on_viscous_face(mesh.number_of_vertices(), false);
  for(face_descriptor f : mesh.faces())
    if(viscous[std::size_t(surface.patch(f))]) {
      out.inflated[std::size_t(f)] = true;
      out.layer_patch[std::size_t(f)] = surface.patch(f);
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        on_viscous_face[std::size_t(v)] = true;
    }
  if(!(flat_angle > 0))
    return out;
  const auto inner = [&](halfedge_descriptor h) { return !mesh.is_border(h) && !mesh.is_border(mesh.opposite(h)); };
  // the two surfaces' model normals at the edge's midpoint
  const auto flat_junction = [&](halfedge_descriptor h) {
    const auto mid = CGAL::midpoint(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
    return CGAL::to_double(CGAL::approximate_angle(brep.normal(std::size_t(surface.patch(mesh.face(h))), mid),
                                                   brep.normal(std::size_t(surface.patch(mesh.face(mesh.opposite(h)))), mid))) <=
           flat_angle;
  };
  // the junction edges (a viscous face on the left), and the B-rep edges flat all along
  std::vector<std::pair<halfedge_descriptor, int>> junction;
  std::vector<char> bent(brep.number_of_edges(), 0);
  for(auto h : mesh.halfedges()) {
    if(!inner(h) || !viscous[std::size_t(surface.patch(mesh.face(h)))] ||
       viscous[std::size_t(surface.patch(mesh.face(mesh.opposite(h))))])
      continue;
    const int e = brep_edge_of_segment(brep, surface, mesh.source(h), mesh.target(h));
    if(e < 0)
      continue;
    junction.emplace_back(h, e);
    if(!flat_junction(h))
      bent[std::size_t(e)] = 1;
  }
  // the flat junction edges; their ends may belong to an apron (see `blocked`)
  std::vector<std::pair<halfedge_descriptor, Patch_id>> flat_edges;
  std::vector<bool> source(mesh.number_of_vertices(), false);
  for(const auto& [h, e] : junction) {
    const Patch_id wall = surface.patch(mesh.face(h));
    if(bent[std::size_t(e)] || !(patch_thickness[std::size_t(wall)] > 0))
      continue;
    flat_edges.emplace_back(h, wall);
    source[std::size_t(mesh.source(h))] = source[std::size_t(mesh.target(h))] = true;
  }
  // a face with the node of another junction: its apron would end inside its patch, flat (its outer prisms flat)
  const auto blocked = [&](face_descriptor f) {
    for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if(on_viscous_face[std::size_t(v)] && !source[std::size_t(v)])
        return true;
    return false;
  };
  // the aprons: from the faces along the flat junction edges, the faces of their patch reached across edges
  // inside its surface (no crease), each connected apron whole or not at all (if it meets another junction,
  // the junctions slide as they would without it)
  std::vector<int> component(mesh.number_of_faces(), -1);
  std::vector<char> kept;
  for(const auto& [seed_edge, wall] : flat_edges) {
    const face_descriptor seed = mesh.face(mesh.opposite(seed_edge));
    if(component[std::size_t(seed)] >= 0)
      continue;
    const int c = int(kept.size());
    std::vector<face_descriptor> faces{seed};
    component[std::size_t(seed)] = c;
    bool whole = true;
    for(std::size_t i = 0; i < faces.size(); ++i) {
      const face_descriptor f = faces[i];
      whole = whole && !blocked(f);
      for(halfedge_descriptor h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        if(!inner(h))
          continue;
        const face_descriptor g = mesh.face(mesh.opposite(h));
        if(surface.patch(g) != surface.patch(f) || component[std::size_t(g)] >= 0 ||
           brep_edge_of_segment(brep, surface, mesh.source(h), mesh.target(h)) >= 0)
          continue;
        component[std::size_t(g)] = c;
        faces.push_back(g);
      }
    }
    kept.push_back(whole ? 1 : 0);
    if(!whole)
      continue;
    for(face_descriptor f : faces) {
      out.inflated[std::size_t(f)] = true;
      out.layer_patch[std::size_t(f)] = wall;
    }
    out.number_of_apron_faces += faces.size();
  }
  // the sources of the aprons kept, each with the taper length of its wall
  std::vector<double> width(mesh.number_of_vertices(), 0);
  std::fill(source.begin(), source.end(), false);
  for(const auto& [h, wall] : flat_edges) {
    if(!kept[std::size_t(component[std::size_t(mesh.face(mesh.opposite(h)))])])
      continue;
    for(vertex_descriptor v : {mesh.source(h), mesh.target(h)}) {
      source[std::size_t(v)] = true;
      width[std::size_t(v)] = (std::max)(width[std::size_t(v)], apron_taper_in_thicknesses * patch_thickness[std::size_t(wall)]);
    }
  }
  if(out.number_of_apron_faces == 0)
    return out;
  // the distances from the sources along the edges of the apron faces (Dijkstra), for the taper
  std::vector<double> distance(mesh.number_of_vertices(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for(std::size_t v = 0; v < source.size(); ++v)
    if(source[v]) {
      distance[v] = 0;
      heap.emplace(0.0, v);
    }
  while(!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if(d > distance[u])
      continue;
    const vertex_descriptor vu{typename Mesh::size_type(u)};
    for(halfedge_descriptor h : CGAL::halfedges_around_target(mesh.halfedge(vu), mesh)) { // h: w -> u
      const auto apron_face = [&](halfedge_descriptor g) {
        return !mesh.is_border(g) && out.inflated[std::size_t(mesh.face(g))] &&
               !viscous[std::size_t(surface.patch(mesh.face(g)))];
      };
      if(!apron_face(h) && !apron_face(mesh.opposite(h)))
        continue;
      const vertex_descriptor w = mesh.source(h);
      const double next =
        d + (Vector_3d::from_point(mesh.point(w)) - Vector_3d::from_point(mesh.point(vu))).length();
      if(next < distance[std::size_t(w)]) {
        distance[std::size_t(w)] = next;
        width[std::size_t(w)] = width[u];
        heap.emplace(next, std::size_t(w));
      }
    }
  }
  for(face_descriptor f : mesh.faces()) {
    if(!out.inflated[std::size_t(f)] || viscous[std::size_t(surface.patch(f))])
      continue;
    for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const std::size_t i = std::size_t(v);
      if(!on_viscous_face[i]) // every apron vertex is reached (its faces grew from a junction); else the least
        out.taper[i] = std::isfinite(distance[i]) && width[i] > 0
                         ? (std::max)(apron_floor_fraction, 1 - (1 - apron_floor_fraction) * distance[i] / width[i])
                         : apron_floor_fraction;
    }
  }
  return out;
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_FLAT_JUNCTION_APRONS_H
