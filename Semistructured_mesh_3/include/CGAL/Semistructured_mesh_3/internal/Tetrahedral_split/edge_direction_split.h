// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The division of prisms and pyramids into tetrahedra (paper section V). The
// nodes are visited in the order of their index; every edge not yet directed
// is directed toward the node being visited, i.e. every edge points to its
// smaller vertex index. A quadrilateral face is cut by the diagonal through
// its smallest vertex, which is where both its edges at that vertex point:
// the choice depends on the face's four indices only, so the two cells that
// share it cut it alike. Around a triangle the edges never run head to tail
// (the smallest vertex receives two arrows), so no prism gets one of the two
// orientations that admit no split (Fig. 8).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_TETRAHEDRAL_SPLIT_EDGE_DIRECTION_SPLIT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_TETRAHEDRAL_SPLIT_EDGE_DIRECTION_SPLIT_H

#include <CGAL/Hybrid_mesh_3.h>

#include <algorithm>
#include <array>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The edge direction of the rule: the vertex the edge (a, b) points to.
inline Vertex_index edge_head(Vertex_index a, Vertex_index b) { return (std::min)(a, b); }

/// Position (0..3) of the vertex of quadrilateral `q` where its diagonal starts:
/// the diagonal is (q[i], q[(i+2)%4]), i the position of the smallest vertex.
inline int quadrilateral_diagonal_start(const std::array<Vertex_index, 4>& q)
{
  return int(std::min_element(q.begin(), q.end()) - q.begin());
}

/// The two tetrahedra of pyramid `p` (base 0..3 counterclockwise seen from the apex 4).
inline std::array<std::array<Vertex_index, 4>, 2> split_pyramid(const std::array<Vertex_index, 5>& p)
{
  const std::array<Vertex_index, 4> base{{p[0], p[1], p[2], p[3]}};
  const int i = quadrilateral_diagonal_start(base) % 2; // diagonal 0-2 or 1-3
  const Vertex_index a = base[std::size_t(i)], b = base[std::size_t(i + 1)], c = base[std::size_t(i + 2)],
                     d = base[std::size_t((i + 3) % 4)];
  return {{{{a, b, c, p[4]}}, {{a, c, d, p[4]}}}};
}

/// The three tetrahedra of prism `p` (bottom 0,1,2 counterclockwise seen from
/// the top 3,4,5; vertex i+3 over vertex i). With the smallest of the six
/// vertices brought to position 0 (turning the prism, or turning it upside
/// down), the quadrilaterals at vertex 0 are cut through it; the third one,
/// (1,2,5,4), through its own smallest vertex.
inline std::array<std::array<Vertex_index, 4>, 3> split_prism(const std::array<Vertex_index, 6>& p)
{
  // the 6 symmetries of the prism that keep its orientation: 3 turns, times upside down
  static constexpr int turn[6][6] = {{0, 1, 2, 3, 4, 5}, {1, 2, 0, 4, 5, 3}, {2, 0, 1, 5, 3, 4},
                                     {3, 5, 4, 0, 2, 1}, {4, 3, 5, 1, 0, 2}, {5, 4, 3, 2, 1, 0}};
  const int smallest = int(std::min_element(p.begin(), p.end()) - p.begin());
  std::array<Vertex_index, 6> v;
  for(int k = 0; k < 6; ++k)
    v[std::size_t(k)] = p[std::size_t(turn[smallest][k])];
  // quadrilateral (1,2,5,4): diagonal 1-5 if its smallest vertex is 1 or 5, else 2-4
  if((std::min)(v[1], v[5]) < (std::min)(v[2], v[4]))
    return {{{{v[0], v[1], v[2], v[5]}}, {{v[0], v[1], v[5], v[4]}}, {{v[0], v[4], v[5], v[3]}}}};
  return {{{{v[0], v[1], v[2], v[4]}}, {{v[0], v[4], v[2], v[5]}}, {{v[0], v[4], v[5], v[3]}}}};
}

/// The two triangles of a boundary quadrilateral (same orientation), cut like the cells.
inline std::array<std::array<Vertex_index, 3>, 2> split_quadrilateral(const std::array<Vertex_index, 4>& q)
{
  const std::size_t i = std::size_t(quadrilateral_diagonal_start(q));
  return {{{{q[i], q[(i + 1) % 4], q[(i + 2) % 4]}}, {{q[i], q[(i + 2) % 4], q[(i + 3) % 4]}}}};
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_TETRAHEDRAL_SPLIT_EDGE_DIRECTION_SPLIT_H
