// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one place where a tagged surface is checked before meshing, used by
// every reader and by the geometry gallery's tests:
// - `make_validated_tagged_surface()` turns a triangle soup read from a file
//   into a `Tagged_surface_mesh`, repairing what can be repaired (duplicate
//   points merged, inconsistent orientation made consistent, components
//   oriented to bound a volume) and refusing the rest with an `Input_error`
//   that names the triangles and patches at fault;
// - `validate_tagged_surface()` checks a surface made in code the same way.
// Every yes/no decision is an exact predicate (collinear, the exact
// triangle-triangle tests of PMP's self-intersection, the orientation tests of
// orient_to_bound_a_volume).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VALIDATE_TAGGED_SURFACE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VALIDATE_TAGGED_SURFACE_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Soup_topology.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3IO
/// What a tagged surface must satisfy, and what may be repaired, when it is
/// read or validated.
struct Tagged_surface_requirements
{
  /// Refuse surfaces with boundary edges (a volume domain must be closed).
  bool require_closed = true;
  /// Flip triangles to make the orientation consistent and orient the
  /// components to bound a volume (normals out of the domain). When false,
  /// a surface needing any flip is refused.
  bool repair_orientation = true;
  /// Refuse surfaces whose triangles intersect other than along shared
  /// vertices and edges (exact test of `PMP::does_self_intersect`).
  bool refuse_self_intersections = true;
  /// For untagged input (OFF, binary STL, PLY without patch property, OBJ
  /// without groups): split the single patch at edges whose normals deviate by
  /// more than this angle, in degrees. A value <= 0 keeps one patch.
  double sharp_angle_for_untagged_input = 0;
};

/// \ingroup PkgSemistructuredMesh3IO
/// What was repaired while reading a surface.
struct Tagged_surface_repairs
{
  std::size_t merged_duplicate_points = 0;
  std::size_t unreferenced_points = 0;
  /// Triangles flipped to make the orientation consistent or to point out of the domain.
  std::size_t flipped_triangles = 0;
};

namespace IO {
namespace internal {

using Semistructured_mesh_3::internal::describe_point;
using Semistructured_mesh_3::internal::Pinched_vertex;
using Semistructured_mesh_3::internal::pinched_vertices;
using Semistructured_mesh_3::internal::Soup_edge_uses;

constexpr std::size_t max_listed_faults = 5;

inline std::string list_and_count(const std::vector<std::string>& items, const std::string& what)
{
  std::ostringstream s;
  s << items.size() << " " << what << ": ";
  for(std::size_t i = 0; i < items.size() && i < max_listed_faults; ++i)
    s << (i ? "; " : "") << items[i];
  if(items.size() > max_listed_faults)
    s << "; ...";
  return s.str();
}

/// True if triangle `t` runs along its edge from `a` to `b`.
inline bool runs_from_to(const std::array<std::size_t, 3>& t, std::size_t a, std::size_t b)
{
  for(int k = 0; k < 3; ++k)
    if(t[k] == a && t[(k + 1) % 3] == b)
      return true;
  return false;
}

template <class Mesh>
std::vector<std::array<typename Mesh::Vertex_index, 3>> face_vertex_triples(const Mesh& mesh)
{
  std::vector<std::array<typename Mesh::Vertex_index, 3>> triples;
  triples.reserve(mesh.number_of_faces());
  for(auto f : mesh.faces()) {
    auto h = mesh.halfedge(f);
    triples.push_back({mesh.target(h), mesh.target(mesh.next(h)), mesh.source(h)});
  }
  return triples;
}

/// Refuses self-intersections, naming the first pairs of faces (with patches).
template <class K>
void refuse_self_intersections(const Tagged_surface_mesh<K>& surface, const std::string& source,
                               const std::vector<std::string>& face_names)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using face_descriptor = typename Tagged_surface_mesh<K>::face_descriptor;
  if(!PMP::does_self_intersect<Semistructured_mesh_3::internal::Parallel_if_safe_tag<K>>(surface.mesh()))
    return;
  std::vector<std::pair<face_descriptor, face_descriptor>> pairs;
  PMP::self_intersections(surface.mesh(), std::back_inserter(pairs));
  std::vector<std::string> items;
  for(const auto& [f, g] : pairs)
    items.push_back(face_names[std::size_t(f)] + " and " + face_names[std::size_t(g)]);
  throw Input_error(source + ": the surface intersects itself: " + list_and_count(items, "pairs of intersecting faces"));
}

template <class K>
std::vector<std::string> default_face_names(const Tagged_surface_mesh<K>& surface)
{
  std::vector<std::string> names(surface.mesh().number_of_faces());
  for(auto f : surface.mesh().faces()) {
    const Patch_id p = surface.patch(f);
    const std::string patch = p >= 0 && std::size_t(p) < surface.number_of_patches()
                                ? surface.patch_names()[std::size_t(p)]
                                : std::to_string(p);
    names[std::size_t(f)] = "face " + std::to_string(std::size_t(f)) + " (patch '" + patch + "')";
  }
  return names;
}

/// Orients every component of a closed surface so that it bounds a volume
/// (outermost components outward, nested ones inward) and returns how many
/// faces changed orientation.
template <class K>
std::size_t orient_to_bound_a_volume(Tagged_surface_mesh<K>& surface)
{
  const auto before = face_vertex_triples(surface.mesh());
  CGAL::Polygon_mesh_processing::orient_to_bound_a_volume(surface.mesh());
  const auto after = face_vertex_triples(surface.mesh());
  std::size_t flipped = 0;
  for(std::size_t i = 0; i < before.size(); ++i) {
    const auto& b = before[i];
    const auto& a = after[i];
    const bool same = (a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[2]) || (a[0] == b[2] && a[1] == b[0]);
    flipped += same ? 0 : 1;
  }
  return flipped;
}

/// Splits the one patch of an untagged surface at its sharp edges.
template <class K>
void split_at_sharp_edges(Tagged_surface_mesh<K>& surface, double angle_in_degrees, const std::string& base_name)
{
  using Mesh = typename Tagged_surface_mesh<K>::Mesh;
  auto is_sharp = surface.mesh().template add_property_map<typename Mesh::Edge_index, bool>("e:ssm3_sharp", false).first;
  auto patches = surface.patch_map();
  const std::size_t n = CGAL::Polygon_mesh_processing::sharp_edges_segmentation(surface.mesh(), angle_in_degrees,
                                                                               is_sharp, patches,
                                                                               CGAL::parameters::first_index(0));
  surface.mesh().remove_property_map(is_sharp);
  surface.patch_names().clear();
  for(std::size_t i = 0; i < n; ++i)
    surface.add_patch(n == 1 ? base_name : base_name + "_" + std::to_string(i));
}

/// Merges the points with identical coordinates (STL repeats them per facet):
/// the triangles then use each point's representative, which is returned.
template <class Point_3>
std::vector<std::size_t> merge_duplicate_points(Tagged_triangle_soup<Point_3>& soup, Tagged_surface_repairs& repairs)
{
  std::vector<std::size_t> order(soup.points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return soup.points[a] < soup.points[b] || (soup.points[a] == soup.points[b] && a < b);
  });
  std::vector<std::size_t> representative(soup.points.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    representative[order[i]] =
      (i > 0 && soup.points[order[i]] == soup.points[order[i - 1]]) ? representative[order[i - 1]] : order[i];
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    repairs.merged_duplicate_points += representative[i] != i ? 1 : 0;
  for(auto& t : soup.triangles)
    for(auto& v : t)
      v = representative[v];

  return representative;
}

/// Refuses the triangles with a repeated vertex or collinear points (exact test).
template <class Point_3>
void refuse_degenerate_triangles(const Tagged_triangle_soup<Point_3>& soup)
{
  const std::string& source = soup.source;
  std::vector<std::string> faults;
  for(std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tri = soup.triangles[t];
    if(tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      faults.push_back(soup.describe_triangle(t) + " has a repeated vertex " +
                       describe_point(soup.points[tri[0] == tri[1] || tri[0] == tri[2] ? tri[0] : tri[1]]));
    else if(CGAL::collinear(soup.points[tri[0]], soup.points[tri[1]], soup.points[tri[2]]))
      faults.push_back(soup.describe_triangle(t) + " has collinear vertices " + describe_point(soup.points[tri[0]]) +
                       " " + describe_point(soup.points[tri[1]]) + " " + describe_point(soup.points[tri[2]]));
  }
  if(!faults.empty())
    throw Input_error(source + ": degenerate input: " + list_and_count(faults, "degenerate triangles"));
}

/// Refuses two triangles with the same three vertices.
template <class Point_3>
void refuse_duplicate_triangles(const Tagged_triangle_soup<Point_3>& soup)
{
  const std::string& source = soup.source;
  std::vector<std::pair<std::array<std::size_t, 3>, std::size_t>> sorted;
  for(std::size_t t = 0; t < soup.triangles.size(); ++t) {
    auto key = soup.triangles[t];
    std::sort(key.begin(), key.end());
    sorted.emplace_back(key, t);
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::string> faults;
  for(std::size_t i = 1; i < sorted.size(); ++i)
    if(sorted[i].first == sorted[i - 1].first)
      faults.push_back(soup.describe_triangle(sorted[i - 1].second) + " and " +
                       soup.describe_triangle(sorted[i].second));
  if(!faults.empty())
    throw Input_error(source + ": non-manifold input: " + list_and_count(faults, "pairs of duplicate triangles"));
}

/// The edges of a soup shared by two triangles (a, b, t1, t2) and the
/// descriptions of those on one triangle only; refuses an edge shared by more.
struct Soup_edges
{
  Soup_edge_uses<std::size_t> uses;
  std::vector<std::array<std::size_t, 4>> manifold_edges; // a, b, t1, t2
  std::vector<std::string> boundary_edges;
};

template <class Point_3>
Soup_edges classify_soup_edges(const Tagged_triangle_soup<Point_3>& soup)
{
  Soup_edges result;
  result.uses = Soup_edge_uses<std::size_t>(soup.triangles);
  std::vector<std::string> non_manifold;
  result.uses.for_each_edge([&](const auto* use, const auto* end) {
    const std::string edge =
      "edge " + describe_point(soup.points[use->low]) + " - " + describe_point(soup.points[use->high]);
    if(end - use == 1)
      result.boundary_edges.push_back(edge + " of " + soup.describe_triangle(use->face));
    else if(end - use == 2)
      result.manifold_edges.push_back({use[0].low, use[0].high, use[0].face, use[1].face});
    else {
      std::string s = edge + " shared by";
      for(const auto* u = use; u < end && u < use + 4; ++u)
        s += " " + soup.describe_triangle(u->face);
      non_manifold.push_back(s + (end - use > 4 ? " ..." : ""));
    }
  });
  if(!non_manifold.empty())
    throw Input_error(soup.source + ": non-manifold input: " +
                      list_and_count(non_manifold, "edges shared by more than two triangles"));
  return result;
}

/// Refuses a vertex whose triangles form more than one fan.
template <class Point_3>
void refuse_non_manifold_vertices(const Tagged_triangle_soup<Point_3>& soup, const Soup_edge_uses<std::size_t>& uses)
{
  std::vector<std::string> faults;
  for(const Pinched_vertex& p : pinched_vertices(soup.triangles, uses))
    faults.push_back("vertex " + describe_point(soup.points[p.vertex]) + " joins " + std::to_string(p.fans) +
                     " separate fans of triangles, one of them " + soup.describe_triangle(p.triangle));
  if(!faults.empty())
    throw Input_error(soup.source + ": non-manifold input: " + list_and_count(faults, "non-manifold vertices"));
}

/// Which triangles to flip (1) for a consistent orientation, each connected
/// component keeping the orientation most of its triangles have; refuses a
/// surface that cannot be oriented.
template <class Point_3>
std::vector<int> consistent_flips(const Tagged_triangle_soup<Point_3>& soup,
                                  const std::vector<std::array<std::size_t, 4>>& manifold_edges)
{
  const std::string& source = soup.source;
  std::vector<int> flip(soup.triangles.size(), -1);
  std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(soup.triangles.size());
  for(const auto& e : manifold_edges) {
    const bool same_direction =
      runs_from_to(soup.triangles[e[2]], e[0], e[1]) == runs_from_to(soup.triangles[e[3]], e[0], e[1]);
    neighbours[e[2]].emplace_back(e[3], same_direction);
    neighbours[e[3]].emplace_back(e[2], same_direction);
  }
  std::vector<std::size_t> component, queue;
  for(std::size_t seed = 0; seed < soup.triangles.size(); ++seed) {
    if(flip[seed] >= 0)
      continue;
    component.clear();
    queue.assign(1, seed);
    flip[seed] = 0;
    while(!queue.empty()) {
      const std::size_t t = queue.back();
      queue.pop_back();
      component.push_back(t);
      for(const auto& [u, same_direction] : neighbours[t]) {
        const int wanted = flip[t] ^ (same_direction ? 1 : 0);
        if(flip[u] < 0) {
          flip[u] = wanted;
          queue.push_back(u);
        } else if(flip[u] != wanted) {
          throw Input_error(source + ": the surface cannot be oriented consistently (non-orientable, like a Moebius "
                                     "strip): the orientations of " +
                            soup.describe_triangle(t) + " and " + soup.describe_triangle(u) +
                            " contradict each other along their shared edge");
        }
      }
    }
    // Keep the orientation most of the component's triangles already have.
    std::size_t flipped = 0;
    for(std::size_t t : component)
      flipped += std::size_t(flip[t]);
    if(2 * flipped > component.size())
      for(std::size_t t : component)
        flip[t] ^= 1;
  }
  return flip;
}

/// Turns a soup read from a file into a validated tagged surface (see the file comment).
template <class K>
Tagged_surface_mesh<K> make_validated_tagged_surface(Tagged_triangle_soup<typename K::Point_3>& soup,
                                                     const Tagged_surface_requirements& requirements,
                                                     Tagged_surface_repairs* repairs_out = nullptr)
{
  Tagged_surface_repairs repairs;
  const std::string& source = soup.source;
  if(soup.triangles.empty())
    throw Input_error(source + ": no triangles in the file (empty or only vertices)");

  const std::vector<std::size_t> representative = merge_duplicate_points(soup, repairs);
  refuse_degenerate_triangles(soup);
  refuse_duplicate_triangles(soup);
  const Soup_edges soup_edges_found = classify_soup_edges(soup);
  const std::vector<std::array<std::size_t, 4>>& manifold_edges = soup_edges_found.manifold_edges;
  const std::vector<std::string>& boundary_edges = soup_edges_found.boundary_edges;
  refuse_non_manifold_vertices(soup, soup_edges_found.uses);
  // Consistent orientation: neighbours across an edge run along it in opposite directions.
  std::vector<int> flip = consistent_flips(soup, manifold_edges);
  // Refused after orientability: a twisted strip is first of all non-orientable.
  if(requirements.require_closed && !boundary_edges.empty())
    throw Input_error(source + ": the surface is open (the domain must be closed): " +
                      list_and_count(boundary_edges, "boundary edges"));
  std::size_t flips = std::size_t(std::count(flip.begin(), flip.end(), 1));
  if(flips > 0 && !requirements.repair_orientation) {
    std::vector<std::string> faults;
    for(std::size_t t = 0; t < flip.size(); ++t)
      if(flip[t] == 1)
        faults.push_back(soup.describe_triangle(t));
    throw Input_error(source + ": inconsistent orientation: " + list_and_count(faults, "triangles to flip"));
  }

  // Build the surface mesh (unreferenced points are dropped).
  Tagged_surface_mesh<K> surface;
  surface.patch_names() = soup.patch_names;
  using vertex_descriptor = typename Tagged_surface_mesh<K>::vertex_descriptor;
  std::vector<vertex_descriptor> vertex_of(soup.points.size(), vertex_descriptor());
  std::vector<bool> used(soup.points.size(), false);
  for(const auto& t : soup.triangles)
    for(std::size_t v : t)
      used[v] = true;
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    if(used[i])
      vertex_of[i] = surface.add_vertex(soup.points[i]);
    else if(representative[i] == i)
      ++repairs.unreferenced_points;
  }
  std::vector<std::string> face_names;
  face_names.reserve(soup.triangles.size());
  for(std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tri = soup.triangles[t];
    if(flip[t])
      surface.add_face(vertex_of[tri[0]], vertex_of[tri[2]], vertex_of[tri[1]], soup.triangle_patches[t]);
    else
      surface.add_face(vertex_of[tri[0]], vertex_of[tri[1]], vertex_of[tri[2]], soup.triangle_patches[t]);
    face_names.push_back(soup.describe_triangle(t));
  }

  if(requirements.refuse_self_intersections)
    refuse_self_intersections(surface, source, face_names);

  // Orient the components to bound a volume: the normals point out of the domain.
  if(CGAL::is_closed(surface.mesh())) {
    const std::size_t reoriented = internal::orient_to_bound_a_volume(surface);
    if(reoriented > 0 && !requirements.repair_orientation)
      throw Input_error(source + ": " + std::to_string(reoriented) +
                        " triangles point into the domain instead of out of it");
    // A triangle flipped twice is back to its input orientation.
    const auto triples = face_vertex_triples(surface.mesh());
    flips = 0;
    for(std::size_t t = 0; t < triples.size(); ++t) {
      const auto& tri = soup.triangles[t];
      const bool as_input = runs_from_to({std::size_t(triples[t][0]), std::size_t(triples[t][1]), std::size_t(triples[t][2])},
                                         std::size_t(vertex_of[tri[0]]), std::size_t(vertex_of[tri[1]]));
      flips += as_input ? 0 : 1;
    }
  }
  repairs.flipped_triangles = flips;

  if(soup.untagged && requirements.sharp_angle_for_untagged_input > 0)
    split_at_sharp_edges(surface, requirements.sharp_angle_for_untagged_input, soup.patch_names.front());

  if(repairs_out != nullptr)
    *repairs_out = repairs;
  return surface;
}

/// Checks a tagged surface made in code (e.g. by the geometry gallery) against
/// the same requirements as a file; throws `Input_error` naming the fault.
/// Orientation is checked, never repaired, here.
template <class K>
void validate_tagged_surface(const Tagged_surface_mesh<K>& surface, const std::string& source,
                             bool require_closed = true)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const auto& mesh = surface.mesh();
  if(mesh.number_of_faces() == 0)
    throw Input_error(source + ": the surface has no faces");
  const auto names = default_face_names(surface);
  std::vector<std::string> faults;
  for(auto f : mesh.faces()) {
    const Patch_id p = surface.patch(f);
    if(p < 0 || std::size_t(p) >= surface.number_of_patches())
      faults.push_back(names[std::size_t(f)] + " has no named patch");
    else if(CGAL::halfedges_around_face(mesh.halfedge(f), mesh).size() != 3)
      faults.push_back(names[std::size_t(f)] + " is not a triangle");
    else if(PMP::is_degenerate_triangle_face(f, mesh))
      faults.push_back(names[std::size_t(f)] + " is degenerate");
  }
  if(!faults.empty())
    throw Input_error(source + ": " + list_and_count(faults, "invalid faces"));
  {
    // linear time: PMP::is_non_manifold_vertex() scans all halfedges per vertex
    std::vector<std::size_t> incoming(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
    for(auto h : mesh.halfedges())
      ++incoming[std::size_t(mesh.target(h))];
    for(auto v : mesh.vertices())
      if(incoming[std::size_t(v)] != CGAL::halfedges_around_target(mesh.halfedge(v), mesh).size())
        faults.push_back("vertex " + describe_point(mesh.point(v)));
  }
  if(!faults.empty())
    throw Input_error(source + ": non-manifold surface: " + list_and_count(faults, "non-manifold vertices"));
  for(auto h : mesh.halfedges())
    if(mesh.is_border(h))
      faults.push_back("edge " + describe_point(mesh.point(mesh.source(h))) + " - " +
                       describe_point(mesh.point(mesh.target(h))) + " of " +
                       names[std::size_t(mesh.face(mesh.opposite(h)))]);
  if(require_closed && !faults.empty())
    throw Input_error(source + ": the surface is open: " + list_and_count(faults, "boundary edges"));
  refuse_self_intersections(surface, source, names);
  if(CGAL::is_closed(mesh)) {
    Tagged_surface_mesh<K> copy = surface;
    const std::size_t reoriented = internal::orient_to_bound_a_volume(copy);
    if(reoriented > 0)
      throw Input_error(source + ": " + std::to_string(reoriented) +
                        " faces point into the domain; faces must be oriented with their normal out of the domain");
  }
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_VALIDATE_TAGGED_SURFACE_H
