// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cells of the layer stack for given node heights: the quadrilateral
// collapse of the paper's Fig. 6c. Each node keeps its column of vertices up
// to its height H; above it, the vertex of layer k is the one of layer H (the
// top edge of each exposed quadrilateral falls into its bottom edge). The
// prism of column c and layer k then keeps the vertices of its nodes clamped
// to their heights: no clamped node leaves a prism, one a pyramid (apex at the
// clamped node), two a tetrahedron, three nothing.
//
// Because the clamp is a function of the node alone, two columns that share
// an edge clamp their common face the same way (a quadrilateral, a triangle
// or nothing): the cells stay conforming, and the top of each column, the
// triangle of its nodes at their heights, makes a front with the topology of
// the wall (it lies on the wall where a whole column is gone).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_COLLAPSE_COLUMNS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_COLLAPSE_COLUMNS_H

#include <CGAL/Hybrid_mesh_3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// A prism column: its three nodes in prism order (local vertex `i` and
/// `i + 3` of its prisms are node `node[i]` at layers `k - 1` and `k`).
struct Column
{
  std::array<std::size_t, 3> node;
};

/// A cell of the layers in the numbering of the inflated stack
/// (`layer * number_of_nodes + node`), in the vertex order of Hybrid_mesh_3.
struct Layer_cell
{
  std::array<Vertex_index, 6> vertices{};
  int size = 0; // 4 tetrahedron, 5 pyramid, 6 prism, 0 none
  std::uint32_t column = 0;
  int layer = 0;
};

/// The vertex numbering of the inflated stack and the clamp of each node to its height.
struct Stack_numbering
{
  std::size_t number_of_nodes = 0;
  const std::vector<int>* height = nullptr;

  Vertex_index vertex(std::size_t node, int layer) const
  {
    return Vertex_index(std::size_t(layer) * number_of_nodes + node);
  }
  Vertex_index clamped(std::size_t node, int layer) const
  {
    return vertex(node, (std::min)(layer, (*height)[node]));
  }
  /// The clamp of a vertex given by its stack number.
  Vertex_index clamped(Vertex_index v) const
  {
    return clamped(std::size_t(v) % number_of_nodes, int(std::size_t(v) / number_of_nodes));
  }
};

/// The cell of column `c` at layer `k` (1 at the wall) once the nodes are clamped.
inline Layer_cell collapsed_cell(const Column& column, std::uint32_t c, int k, const Stack_numbering& numbering)
{
  Layer_cell cell;
  cell.column = c;
  cell.layer = k;
  std::array<Vertex_index, 3> bottom, top;
  int number_clamped = 0, clamped_node = -1, free_node = -1;
  for(int i = 0; i < 3; ++i) {
    bottom[std::size_t(i)] = numbering.clamped(column.node[std::size_t(i)], k - 1);
    top[std::size_t(i)] = numbering.clamped(column.node[std::size_t(i)], k);
    if(bottom[std::size_t(i)] == top[std::size_t(i)]) {
      ++number_clamped;
      clamped_node = i;
    } else
      free_node = i;
  }
  switch(number_clamped) {
  case 0:
    cell.size = 6;
    cell.vertices = {{bottom[0], bottom[1], bottom[2], top[0], top[1], top[2]}};
    break;
  case 1: {
    // The quadrilateral opposite the clamped node, (j, l, l+3, j+3) out of the prism,
    // is the base, counterclockwise seen from the apex: (j, j+3, l+3, l).
    const std::size_t i = std::size_t(clamped_node), j = (i + 1) % 3, l = (i + 2) % 3;
    cell.size = 5;
    cell.vertices = {{bottom[j], top[j], top[l], bottom[l], bottom[i], 0}};
    break;
  }
  case 2:
    cell.size = 4;
    cell.vertices = {{bottom[0], bottom[1], bottom[2], top[std::size_t(free_node)], 0, 0}};
    break;
  default: cell.size = 0;
  }
  return cell;
}

/// The tetrahedra of one admissible split of `cell`, the same for every
/// cell that shares a quadrilateral face: each quadrilateral is cut along
/// the diagonal through its vertex of least index (paper section V; such
/// diagonals never run head to tail around a prism, so the split exists).
/// Returns the number of tetrahedra (1 to 3).
inline int consistent_split(const Layer_cell& cell, std::array<std::array<Vertex_index, 4>, 3>& tetrahedra)
{
  const auto& v = cell.vertices;
  if(cell.size == 4) {
    tetrahedra[0] = {{v[0], v[1], v[2], v[3]}};
    return 1;
  }
  if(cell.size == 5) {
    const Vertex_index least = (std::min)({v[0], v[1], v[2], v[3]});
    if(least == v[0] || least == v[2]) {
      tetrahedra[0] = {{v[0], v[1], v[2], v[4]}};
      tetrahedra[1] = {{v[0], v[2], v[3], v[4]}};
    } else {
      tetrahedra[0] = {{v[0], v[1], v[3], v[4]}};
      tetrahedra[1] = {{v[1], v[2], v[3], v[4]}};
    }
    return 2;
  }
  // The diagonals of the quadrilaterals (0,1,4,3), (1,2,5,4), (2,0,3,5): 0-4 or 1-3, 1-5 or 2-4, 2-3 or 0-5.
  const auto through_least = [&](int a, int b, int c, int d) { // true: the diagonal a-c
    const Vertex_index least = (std::min)({v[std::size_t(a)], v[std::size_t(b)], v[std::size_t(c)], v[std::size_t(d)]});
    return least == v[std::size_t(a)] || least == v[std::size_t(c)];
  };
  const bool d04 = through_least(0, 1, 4, 3), d15 = through_least(1, 2, 5, 4), d23 = through_least(2, 0, 3, 5);
  // The splits of Cell_splits<6>, by the diagonals taken.
  static const int split[8][3][4] = {
    // d04 d15 d23 = 000 and 111 run head to tail: no split (not reached)
    {{0, 1, 2, 3}, {1, 4, 5, 3}, {1, 5, 2, 3}}, // 000 (unused)
    {{0, 1, 2, 3}, {1, 4, 2, 3}, {4, 5, 2, 3}}, // 001: 1-3, 2-4, 2-3
    {{0, 1, 2, 5}, {0, 3, 1, 5}, {3, 4, 1, 5}}, // 010: 1-3, 1-5, 0-5
    {{0, 1, 2, 3}, {1, 4, 5, 3}, {1, 5, 2, 3}}, // 011: 1-3, 1-5, 2-3
    {{0, 1, 2, 4}, {2, 5, 0, 4}, {5, 3, 0, 4}}, // 100: 0-4, 2-4, 0-5
    {{0, 1, 2, 4}, {2, 5, 3, 4}, {2, 3, 0, 4}}, // 101: 0-4, 2-4, 2-3
    {{0, 1, 2, 5}, {0, 3, 4, 5}, {0, 4, 1, 5}}, // 110: 0-4, 1-5, 0-5
    {{0, 1, 2, 5}, {0, 3, 4, 5}, {0, 4, 1, 5}}  // 111 (unused)
  };
  const int code = (d04 ? 4 : 0) + (d15 ? 2 : 0) + (d23 ? 1 : 0);
  const int(*chosen)[4] = split[code];
  for(int t = 0; t < 3; ++t)
    for(int k = 0; k < 4; ++k)
      tetrahedra[std::size_t(t)][std::size_t(k)] = v[std::size_t(chosen[t][k])];
  return 3;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_STACK_COLLAPSE_COLUMNS_H
