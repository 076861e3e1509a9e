// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// orient_boundary_faces_outward: a file written by another tool may orient its
// boundary faces any way (Gmsh orients them as their geometric surface). The
// Hybrid_mesh_3 contract is "normal out of the domain", and it can be restored
// without any geometry: a face that is the face of exactly one cell takes the
// orientation of that cell's outward local face (Cell_faces). The decision is
// combinatorial, hence exact.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_ORIENT_BOUNDARY_FACES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_ORIENT_BOUNDARY_FACES_H

#include <CGAL/Hybrid_mesh_3.h>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// True if the cycle `b` (of `n` vertices) is a rotation of the cycle `a`.
inline bool same_cycle(const std::array<Vertex_index, 4>& a, const std::array<Vertex_index, 4>& b, int n)
{
  for(int shift = 0; shift < n; ++shift) {
    bool equal = true;
    for(int i = 0; i < n && equal; ++i)
      equal = a[std::size_t(i)] == b[std::size_t((i + shift) % n)];
    if(equal)
      return true;
  }
  return false;
}

/// Reorients the boundary faces that bound exactly one cell so that they point
/// out of it; returns how many were flipped. Faces bounding no cell or two
/// cells (an interior surface) are left as they are.
template <class GT> std::size_t orient_boundary_faces_outward(Hybrid_mesh_3<GT>& mesh)
{
  constexpr Vertex_index none = std::numeric_limits<Vertex_index>::max();
  using Key = std::array<Vertex_index, 4>;
  struct Face_reference
  {
    Key key;
    std::size_t index; // in the triangles, then in the quadrilaterals (offset by their count)
  };
  const std::size_t T = mesh.boundary_triangles().size();
  std::vector<Face_reference> faces;
  faces.reserve(mesh.number_of_boundary_faces());
  auto sorted_key = [&](const auto& vertices, int n) {
    Key key{none, none, none, none};
    for(int i = 0; i < n; ++i)
      key[std::size_t(i)] = vertices[std::size_t(i)];
    std::sort(key.begin(), key.begin() + n);
    return key;
  };
  for(std::size_t f = 0; f < T; ++f)
    faces.push_back({sorted_key(mesh.boundary_triangles()[f].vertices, 3), f});
  for(std::size_t f = 0; f < mesh.boundary_quadrilaterals().size(); ++f)
    faces.push_back({sorted_key(mesh.boundary_quadrilaterals()[f].vertices, 4), T + f});
  std::sort(faces.begin(), faces.end(), [](const Face_reference& a, const Face_reference& b) {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  });

  std::vector<int> cells_of_face(faces.size(), 0);
  std::vector<Key> outward(faces.size());
  auto visit = [&](const auto& cells) {
    using Cell = typename std::decay_t<decltype(cells)>::value_type;
    using Faces = Cell_faces<int(std::tuple_size<decltype(Cell::vertices)>::value)>;
    for(const auto& cell : cells)
      for(int lf = 0; lf < Faces::number_of_faces; ++lf) {
        const int n = Faces::face[lf][3] < 0 ? 3 : 4;
        Key oriented{none, none, none, none};
        for(int i = 0; i < n; ++i)
          oriented[std::size_t(i)] = cell.vertices[std::size_t(Faces::face[lf][i])];
        const Key key = sorted_key(oriented, n);
        auto range = std::equal_range(faces.begin(), faces.end(), Face_reference{key, 0},
                                      [](const Face_reference& a, const Face_reference& b) { return a.key < b.key; });
        for(auto it = range.first; it != range.second; ++it) {
          const std::size_t slot = std::size_t(it - faces.begin());
          ++cells_of_face[slot];
          outward[slot] = oriented;
        }
      }
  };
  visit(mesh.tetrahedra());
  visit(mesh.pyramids());
  visit(mesh.prisms());

  std::size_t flipped = 0;
  for(std::size_t slot = 0; slot < faces.size(); ++slot) {
    if(cells_of_face[slot] != 1)
      continue;
    const std::size_t index = faces[slot].index;
    auto flip_if_inward = [&](auto& vertices, int n) {
      Key current{none, none, none, none}, reversed{none, none, none, none};
      for(int i = 0; i < n; ++i) {
        current[std::size_t(i)] = vertices[std::size_t(i)];
        reversed[std::size_t(i)] = vertices[std::size_t((n - i) % n)];
      }
      if(!same_cycle(outward[slot], current, n) && same_cycle(outward[slot], reversed, n)) {
        for(int i = 0; i < n; ++i)
          vertices[std::size_t(i)] = reversed[std::size_t(i)];
        ++flipped;
      }
    };
    if(index < T)
      flip_if_inward(mesh.boundary_triangles()[index].vertices, 3);
    else
      flip_if_inward(mesh.boundary_quadrilaterals()[index - T].vertices, 4);
  }
  return flipped;
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_ORIENT_BOUNDARY_FACES_H
