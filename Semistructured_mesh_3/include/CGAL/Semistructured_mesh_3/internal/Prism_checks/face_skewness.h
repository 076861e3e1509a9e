// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The skewness of the faces of the layer cells, as OpenFOAM's checkMesh
// measures it (Finite_volume_geometry.h): every face two cells share, and
// every side face that lies on a patch the layers slide on (a boundary face
// of the finished mesh). A valid stack can still be skew past what a solver
// accepts where its geometry forces it, and nowhere else:
// - in a sharp concave corner between two viscous walls the two stacks meet
//   on a face along the bisector, as short as a layer is thick, while the
//   cells on either side reach a surface spacing along their walls: for
//   layers much thinner than the spacing the skewness of that face is about
//   2.5 cot(a / 2) whatever the sizes (a the corner's angle), above 4 below
//   about 64 degrees;
// - where a patch continues the wall flat, a column sliding on it lies in the
//   wall's plane, and its side face on the patch is far from the cell centre
//   for its height.
// Such a face tags its cells at their layer (the removal takes them with the
// cells above, and the front steps or collapses around them, as for any
// failing cell). The measure is a quality figure in doubles, never a
// validity decision.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_FACE_SKEWNESS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_FACE_SKEWNESS_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

/// What `tag_skew_faces()` found.
struct Skew_faces
{
  std::size_t number_of_faces = 0; ///< faces above the bound
  double worst = 0;                ///< the largest skewness measured
};

namespace face_skewness_detail {

struct Cell_geometry
{
  std::array<Face_centre_and_area, 5> faces;
  std::array<std::array<Vector_3d, 4>, 5> points;
  std::array<int, 5> sizes{};
  int number_of_faces = 0;
  Vector_3d centre;
};

inline int number_of_faces_of(int size) { return size == 4 ? 4 : 5; }

inline const int* local_face(int size, int f)
{
  return size == 4 ? Cell_faces<4>::face[f] : size == 5 ? Cell_faces<5>::face[f] : Cell_faces<6>::face[f];
}

template <class Point>
Cell_geometry geometry_of(const Layer_cell& cell, const std::vector<Point>& points)
{
  Cell_geometry g;
  g.number_of_faces = number_of_faces_of(cell.size);
  for(int f = 0; f < g.number_of_faces; ++f) {
    const int* corners = local_face(cell.size, f);
    const int n = corners[3] < 0 ? 3 : 4;
    for(int i = 0; i < n; ++i)
      g.points[std::size_t(f)][std::size_t(i)] =
        Vector_3d::from_point(points[std::size_t(cell.vertices[std::size_t(corners[i])])]);
    g.sizes[std::size_t(f)] = n;
    g.faces[std::size_t(f)] = face_centre_and_area(g.points[std::size_t(f)].data(), n);
  }
  g.centre = cell_centre_and_volume(g.faces.data(), g.number_of_faces).centre;
  return g;
}

// The worst boundary skewness the face `f` of `g` (on a patch) can take once its cell is split into
// tetrahedra, whichever admissible split is chosen: each triangle of the face (a quadrilateral's four, from
// its two diagonals) against the tetrahedron it makes with any corner of the cell off the face (the
// tetrahedron a split puts on that triangle is one of these). A tetrahedron's centre is its centroid.
template <class Point>
double worst_split_boundary_skewness(const Layer_cell& cell, int face, const std::vector<Point>& points)
{
  const int* corners = local_face(cell.size, face);
  const int n = corners[3] < 0 ? 3 : 4;
  std::array<Vector_3d, 6> at{};
  for(int i = 0; i < cell.size; ++i)
    at[std::size_t(i)] = Vector_3d::from_point(points[std::size_t(cell.vertices[std::size_t(i)])]);
  static constexpr int quad_triangles[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};
  double worst = 0;
  for(int t = 0; t < (n == 4 ? 4 : 1); ++t) {
    std::array<Vector_3d, 3> triangle{};
    for(int j = 0; j < 3; ++j)
      triangle[std::size_t(j)] = at[std::size_t(corners[n == 4 ? quad_triangles[t][j] : j])];
    const Face_centre_and_area f = face_centre_and_area(triangle.data(), 3);
    for(int apex = 0; apex < cell.size; ++apex) {
      if(std::find(corners, corners + n, apex) != corners + n)
        continue;
      const Vector_3d centre = (triangle[0] + triangle[1] + triangle[2] + at[std::size_t(apex)]) * 0.25;
      worst = (std::max)(worst, boundary_face_skewness(centre, f, triangle.data(), 3));
    }
  }
  return worst;
}

} // namespace face_skewness_detail

/// Measures the skewness of the faces of `cells` (vertices numbered
/// `layer * number_of_nodes + node` in `points`) and, where a face's exceeds
/// `max_skewness`, lowers `tag[c]` to the layer of each cell on it (column
/// `c`). `sliding[node]` gives the patches a node slides on (-1: none): an
/// unshared side face whose two nodes slide on a common patch lies on it.
/// With `split`, the cells will be split into tetrahedra: a face on a patch
/// counts with the worst skewness its triangles can take in any split.
template <class Point>
Skew_faces tag_skew_faces(const std::vector<Layer_cell>& cells, const std::vector<Point>& points,
                          std::size_t number_of_nodes, const std::vector<std::array<Patch_id, 2>>& sliding,
                          double max_skewness, std::vector<int>& tag, bool split = false, bool parallel = true)
{
  namespace D = face_skewness_detail;
  using Key = std::array<Vertex_index, 4>;
  constexpr Vertex_index none = (std::numeric_limits<Vertex_index>::max)();
  // every face of every cell, by its sorted vertices (a triangle's fourth is `none`)
  std::vector<std::pair<Key, std::uint64_t>> faces;
  faces.reserve(5 * cells.size());
  for(std::size_t i = 0; i < cells.size(); ++i) {
    const Layer_cell& cell = cells[i];
    for(int f = 0; f < D::number_of_faces_of(cell.size); ++f) {
      const int* corners = D::local_face(cell.size, f);
      Key key{{none, none, none, none}};
      for(int j = 0; j < 4 && corners[j] >= 0; ++j)
        key[std::size_t(j)] = cell.vertices[std::size_t(corners[j])];
      std::sort(key.begin(), key.end());
      faces.push_back({key, std::uint64_t(i) * 8 + std::uint64_t(f)});
    }
  }
  sort_in_parallel(faces.begin(), faces.end(), parallel); // a total order
  // the centre of every cell, once
  std::vector<Vector_3d> centre(cells.size());
  for_each_index(0, cells.size(), [&](std::size_t i) { centre[i] = D::geometry_of(cells[i], points).centre; },
                 parallel);
  // the faces, each with the cells on it: the first of them and the number
  std::vector<std::size_t> first;
  for(std::size_t k = 0; k < faces.size();) {
    first.push_back(k);
    std::size_t end = k + 1;
    while(end < faces.size() && faces[end].first == faces[k].first)
      ++end;
    k = end;
  }
  first.push_back(faces.size());
  const auto node_of = [&](Vertex_index v) { return std::size_t(v) % number_of_nodes; };
  // the skewness of each face two cells share and of each side face on a patch the layers slide on, -1 else
  std::vector<double> skewness(first.size() - 1, -1);
  for_each_index(0, skewness.size(), [&](std::size_t g) {
    const std::size_t k = first[g], end = first[g + 1];
    if(end > k + 2)
      return;
    const std::size_t owner = std::size_t(faces[k].second / 8);
    const int owner_face = int(faces[k].second % 8);
    const int* corners = D::local_face(cells[owner].size, owner_face);
    const int n = corners[3] < 0 ? 3 : 4;
    std::array<Vector_3d, 4> face_points;
    for(int i = 0; i < n; ++i)
      face_points[std::size_t(i)] =
        Vector_3d::from_point(points[std::size_t(cells[owner].vertices[std::size_t(corners[i])])]);
    const auto face = [&] { return face_centre_and_area(face_points.data(), n); };
    if(end == k + 2) { // shared by two cells
      const std::size_t neighbour = std::size_t(faces[k + 1].second / 8);
      skewness[g] = interior_face_skewness(centre[owner], centre[neighbour], face(), face_points.data(), n);
      return;
    }
    // a side face (two nodes) whose nodes slide on a common patch: a boundary face of the mesh
    const Key& key = faces[k].first;
    std::array<std::size_t, 4> nodes{};
    std::size_t distinct = 0;
    for(Vertex_index v : key) {
      if(v == none)
        continue;
      const std::size_t node = node_of(v);
      if(std::find(nodes.begin(), nodes.begin() + std::ptrdiff_t(distinct), node) ==
         nodes.begin() + std::ptrdiff_t(distinct))
        nodes[distinct++] = node;
    }
    bool on_patch = false;
    if(distinct == 2)
      for(Patch_id p : sliding[nodes[0]])
        on_patch = on_patch || (p >= 0 && (sliding[nodes[1]][0] == p || sliding[nodes[1]][1] == p));
    if(!on_patch)
      return;
    double s = boundary_face_skewness(centre[owner], face(), face_points.data(), n);
    if(split)
      s = (std::max)(s, D::worst_split_boundary_skewness(cells[owner], owner_face, points));
    skewness[g] = s;
  }, parallel);
  Skew_faces found;
  const auto fail = [&](std::size_t i, double s) {
    found.worst = (std::max)(found.worst, s);
    if(!(s > max_skewness))
      return false;
    tag[cells[i].column] = (std::min)(tag[cells[i].column], cells[i].layer);
    return true;
  };
  for(std::size_t g = 0; g + 1 < first.size(); ++g) {
    if(skewness[g] < 0)
      continue;
    const std::size_t k = first[g];
    if(fail(std::size_t(faces[k].second / 8), skewness[g])) {
      if(first[g + 1] == k + 2)
        fail(std::size_t(faces[k + 1].second / 8), skewness[g]);
      ++found.number_of_faces;
    }
  }
  return found;
}

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_FACE_SKEWNESS_H
