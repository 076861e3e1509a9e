// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dynamic_box_octree: a loose octree of axis-aligned boxes, each known by an
// integer id, with insertion, removal and box queries. Advancing fronts insert
// and remove faces all the time and their sizes span decades (prism tops next to
// a far field), which rules out a uniform grid and CGAL's static AABB tree.
//
// A box lives in the deepest node whose cell is at least as large as the box and
// holds its centre; the node's loose bounds (its cell grown by half a cell on
// every side) then contain the box. Box comparisons are on the doubles
// themselves, so "these boxes are disjoint" is an exact statement.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_DYNAMIC_BOX_OCTREE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_DYNAMIC_BOX_OCTREE_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// An axis-aligned box with double bounds.
struct Box_3
{
  std::array<double, 3> min{{0, 0, 0}}, max{{0, 0, 0}};

  template <class Point>
  static Box_3 around(std::initializer_list<const Point*> points)
  {
    Box_3 b;
    bool first = true;
    for(const Point* p : points) {
      const double c[3] = {CGAL::to_double(p->x()), CGAL::to_double(p->y()), CGAL::to_double(p->z())};
      for(int i = 0; i < 3; ++i) {
        if(first || c[i] < b.min[i])
          b.min[i] = c[i];
        if(first || c[i] > b.max[i])
          b.max[i] = c[i];
      }
      first = false;
    }
    return b;
  }

  void extend(const Box_3& o)
  {
    for(int i = 0; i < 3; ++i) {
      min[i] = (std::min)(min[i], o.min[i]);
      max[i] = (std::max)(max[i], o.max[i]);
    }
  }

  /// Closed boxes: touching counts as overlapping (conservative for the exact tests after it).
  bool overlaps(const Box_3& o) const
  {
    return min[0] <= o.max[0] && o.min[0] <= max[0] && min[1] <= o.max[1] && o.min[1] <= max[1] &&
           min[2] <= o.max[2] && o.min[2] <= max[2];
  }

  double largest_side() const { return (std::max)({max[0] - min[0], max[1] - min[1], max[2] - min[2]}); }
};

class Dynamic_box_octree
{
public:
  using Id = std::uint32_t;

  /// Empties the tree and sets the region that every later box's centre lies in.
  void reset(const Box_3& domain)
  {
    nodes_.clear();
    place_.clear();
    const double side = (std::max)(domain.largest_side(), 1e-300) * 1.0625;
    Node root;
    for(int i = 0; i < 3; ++i)
      root.corner[i] = 0.5 * (domain.min[i] + domain.max[i]) - 0.5 * side;
    root.side = side;
    nodes_.push_back(root);
    size_ = 0;
  }

  std::size_t size() const { return size_; }

  void insert(Id id, const Box_3& box)
  {
    if(place_.size() <= id)
      place_.resize(std::size_t(id) + 1, Place{});
    const double extent = box.largest_side();
    double centre[3];
    for(int i = 0; i < 3; ++i)
      centre[i] = 0.5 * (box.min[i] + box.max[i]);
    std::int32_t n = 0;
    for(int depth = 0; depth < max_depth && nodes_[std::size_t(n)].side * 0.25 >= extent; ++depth) {
      const Node& node = nodes_[std::size_t(n)];
      const double half = node.side * 0.5;
      int octant = 0;
      for(int i = 0; i < 3; ++i)
        if(centre[i] >= node.corner[i] + half)
          octant |= (1 << i);
      std::int32_t child = node.child[octant];
      if(child < 0) {
        Node c;
        for(int i = 0; i < 3; ++i)
          c.corner[i] = node.corner[i] + ((octant >> i) & 1 ? half : 0.0);
        c.side = half;
        c.parent = n;
        child = std::int32_t(nodes_.size());
        nodes_[std::size_t(n)].child[octant] = child;
        nodes_.push_back(c); // invalidates `node`
      }
      n = child;
    }
    Node& target = nodes_[std::size_t(n)];
    place_[id] = Place{n, std::uint32_t(target.items.size())};
    target.items.push_back(Item{id, box});
    for(std::int32_t m = n; m >= 0; m = nodes_[std::size_t(m)].parent)
      ++nodes_[std::size_t(m)].count;
    ++size_;
  }

  void remove(Id id)
  {
    const Place p = place_[id];
    Node& node = nodes_[std::size_t(p.node)];
    const Item moved = node.items.back();
    node.items[p.position] = moved;
    place_[moved.id].position = p.position;
    node.items.pop_back();
    place_[id] = Place{};
    for(std::int32_t m = p.node; m >= 0; m = nodes_[std::size_t(m)].parent)
      --nodes_[std::size_t(m)].count;
    --size_;
  }

  /// Calls `f(id)` for every stored box that overlaps `query` (closed boxes).
  template <class F>
  void for_each_overlapping(const Box_3& query, F&& f) const
  {
    if(nodes_.empty() || nodes_[0].count == 0 || !loose_bounds_overlap(nodes_[0].corner, nodes_[0].side, query))
      return;
    std::int32_t stack[8 * max_depth + 8];
    int top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const Node& node = nodes_[std::size_t(stack[--top])];
      for(const Item& item : node.items)
        if(item.box.overlaps(query))
          f(item.id);
      // A child's bounds follow from its parent's: test them before touching the child.
      const double half = 0.5 * node.side;
      for(int octant = 0; octant < 8; ++octant) {
        const std::int32_t c = node.child[octant];
        if(c < 0)
          continue;
        const double corner[3] = {node.corner[0] + ((octant & 1) ? half : 0.0),
                                  node.corner[1] + ((octant & 2) ? half : 0.0),
                                  node.corner[2] + ((octant & 4) ? half : 0.0)};
        if(loose_bounds_overlap(corner, half, query) && nodes_[std::size_t(c)].count > 0)
          stack[top++] = c;
      }
    }
  }

private:
  static constexpr int max_depth = 40;

  // A node's loose bounds: its cell grown by half a cell on every side.
  static bool loose_bounds_overlap(const double* corner, double side, const Box_3& query)
  {
    const double margin = 0.5 * side;
    for(int i = 0; i < 3; ++i)
      if(query.max[i] < corner[i] - margin || corner[i] + side + margin < query.min[i])
        return false;
    return true;
  }

  struct Item
  {
    Id id;
    Box_3 box;
  };

  struct Node
  {
    double corner[3] = {0, 0, 0};
    double side = 0;
    std::int32_t parent = -1;
    std::int32_t child[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    std::uint32_t count = 0; // boxes in this subtree
    std::vector<Item> items;
  };

  struct Place
  {
    std::int32_t node = -1;
    std::uint32_t position = 0;
  };

  std::vector<Node> nodes_;
  std::vector<Place> place_;
  std::size_t size_ = 0;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_DYNAMIC_BOX_OCTREE_H
