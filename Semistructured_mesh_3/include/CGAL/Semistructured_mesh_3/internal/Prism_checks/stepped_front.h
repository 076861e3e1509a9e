// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The node heights that make the stepped front of the paper's Fig. 6b. A
// rejected cell at layer k of a column brings the nodes of that column down
// to layer k - 1; then no node may stand more than `max_layer_step` layers
// above a neighbour. Last, a column with two nodes on the wall would keep a
// cell that touches the wall along an edge only if the column on the other
// side of that edge kept one too, pinching the layer region there; their
// third nodes go down too.
//
// The paper steps the front because the quadrilaterals a removal exposes,
// cut into triangles, are slivers. Here no quadrilateral is ever exposed:
// the collapse (collapse_columns.h) makes the front the tops of the columns,
// each the triangle of its nodes at their heights, a lifted copy of its wall
// face. What a step can still spoil is the tilt of such a top, so the steps
// are limited where a top turns from its wall face by more than the twist
// bound of the prisms (measured in doubles, like the other quality bounds),
// not by a count of layers everywhere; a count of layers remains an option.
// A tilted top is first made level enough by thinning its highest nodes
// (their whole column pulled towards the wall, every layer kept), down to a
// least fraction of their thickness; only then do they lose a layer. So a
// column removed next to full ones leaves a ramp of thinner columns around
// it, not a ramp of columns with fewer layers.
// Heights and thicknesses only ever decrease, so the rounds of check and
// removal end.
#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_STEPPED_FRONT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_STEPPED_FRONT_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/cell_tests.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

/// Lowers `height` until no node stands more than `step` above a neighbour
/// (`neighbors[v]`): a bucket queue from the lowest height, O(nodes + edges).
inline void limit_steps(const std::vector<std::vector<std::size_t>>& neighbors, int step, int top,
                        std::vector<int>& height)
{
  std::vector<std::vector<std::size_t>> bucket(std::size_t(top) + 1);
  for(std::size_t v = 0; v < height.size(); ++v)
    bucket[std::size_t(height[v])].push_back(v);
  for(int h = 0; h <= top; ++h)
    for(std::size_t i = 0; i < bucket[std::size_t(h)].size(); ++i) {
      const std::size_t v = bucket[std::size_t(h)][i];
      if(height[v] != h)
        continue; // lowered since it was queued
      for(std::size_t u : neighbors[v])
        if(height[u] > h + step) {
          height[u] = h + step;
          bucket[std::size_t(h + step)].push_back(u);
        }
    }
}

/// The two columns on each edge between columns (the third node of each):
/// where both keep a cell while the edge's nodes are on the wall, the layer
/// region would touch itself along the edge.
struct Inner_edge
{
  std::size_t a, b;
  std::array<std::size_t, 2> third;
};

inline std::vector<Inner_edge> inner_edges(const std::vector<Column>& columns)
{
  std::vector<std::array<std::size_t, 3>> half; // (smaller node, larger node, third node)
  for(const Column& c : columns)
    for(int i = 0; i < 3; ++i) {
      const std::size_t u = c.node[std::size_t(i)], v = c.node[std::size_t((i + 1) % 3)],
                        w = c.node[std::size_t((i + 2) % 3)];
      half.push_back({{(std::min)(u, v), (std::max)(u, v), w}});
    }
  std::sort(half.begin(), half.end());
  std::vector<Inner_edge> edges;
  for(std::size_t i = 0; i + 1 < half.size(); ++i)
    if(half[i][0] == half[i + 1][0] && half[i][1] == half[i + 1][1]) {
      edges.push_back(Inner_edge{half[i][0], half[i][1], {{half[i][2], half[i + 1][2]}}});
      ++i;
    }
  return edges;
}

/// Where an edge has both nodes on the wall and both its columns keep a cell
/// (their third nodes stand above the wall), brings the third nodes down to
/// the wall: the two cells would meet along the edge only. Returns true if it
/// changed a height.
inline bool remove_wall_pinches(const std::vector<Inner_edge>& edges, std::vector<int>& height)
{
  bool changed = false;
  for(const Inner_edge& e : edges)
    if(height[e.a] == 0 && height[e.b] == 0 && height[e.third[0]] > 0 && height[e.third[1]] > 0) {
      height[e.third[0]] = 0;
      height[e.third[1]] = 0;
      changed = true;
    }
  return changed;
}

/// Where the top of a column (the triangle of its nodes at their heights, in
/// `points`, numbered `layer * number_of_nodes + node`) is not level and turns
/// by more than `max_tilt` degrees from the column's wall face, thins its
/// highest nodes (`thin(node)`: pulls the node's column towards the wall and
/// returns true, or returns false when the node may not be thinner) or else
/// lowers them by one layer. A level top is the top of an inflated layer,
/// which the checks judge. Returns true if it changed a height or a point.
template <class Point, class Thin>
bool limit_top_tilt(const std::vector<Column>& columns, const std::vector<Point>& points, std::size_t number_of_nodes,
                    double max_tilt, std::vector<int>& height, const Thin& thin)
{
  bool changed = false;
  for(const Column& c : columns) {
    const int highest = (std::max)({height[c.node[0]], height[c.node[1]], height[c.node[2]]});
    if(highest == (std::min)({height[c.node[0]], height[c.node[1]], height[c.node[2]]}))
      continue;
    std::array<Vector_3d, 3> wall, top;
    for(std::size_t i = 0; i < 3; ++i) {
      wall[i] = Vector_3d::from_point(points[c.node[i]]);
      top[i] = Vector_3d::from_point(points[std::size_t(height[c.node[i]]) * number_of_nodes + c.node[i]]);
    }
    if(angle_between((wall[1] - wall[0]).cross(wall[2] - wall[0]), (top[1] - top[0]).cross(top[2] - top[0])) <=
       max_tilt)
      continue;
    for(std::size_t v : c.node)
      if(height[v] == highest && !thin(v))
        --height[v];
    changed = true;
  }
  return changed;
}

/// Lowers the node heights for the column tags (`tag[c]`: the lowest layer
/// to remove, above `top` for none), then limits the steps to `step` layers
/// and the tilt of the column tops to `max_tilt` degrees (thinning first, see
/// limit_top_tilt()), and removes the wall pinches, until all three hold.
template <class Point, class Thin>
void lower_node_heights(const std::vector<Column>& columns, const std::vector<Inner_edge>& edges,
                        const std::vector<int>& tag, const std::vector<std::vector<std::size_t>>& neighbors, int step,
                        int top, const std::vector<Point>& points, double max_tilt, std::vector<int>& height,
                        const Thin& thin)
{
  for(std::size_t c = 0; c < columns.size(); ++c)
    if(tag[c] <= top)
      for(std::size_t v : columns[c].node)
        height[v] = (std::min)(height[v], tag[c] - 1);
  bool changed = true;
  while(changed) {
    limit_steps(neighbors, step, top, height);
    changed = limit_top_tilt(columns, points, neighbors.size(), max_tilt, height, thin);
    changed = remove_wall_pinches(edges, height) || changed;
  }
}

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_STEPPED_FRONT_H
