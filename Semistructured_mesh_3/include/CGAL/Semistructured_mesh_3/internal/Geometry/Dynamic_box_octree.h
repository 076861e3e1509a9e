// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dynamic_box_octree: a loose octree of axis-aligned boxes, each known by an
// integer id, with insertion, removal and box queries. Advancing fronts insert
// and remove faces all the time and their sizes span decades (prism tops next to
// a far field), which rules out a uniform grid and CGAL's static AABB tree.
//
// A box lives in the deepest node whose cell is at least twice as large as the
// box and holds its centre; the node's loose bounds (its cell grown by
// `loose_margin` of a cell on every side, stored in the node) then contain the
// box. Insertion checks that containment on the stored bounds, and a box that
// rounding puts outside goes to the parent, up to the root, whose boxes every
// query tests; a query enters a node only if it meets the stored bounds. All
// comparisons are on the doubles themselves, so a stored box that meets the
// query is always found and "these boxes are disjoint" is an exact statement.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_DYNAMIC_BOX_OCTREE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_DYNAMIC_BOX_OCTREE_H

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
    // all six comparisons, no early exit: in the octree's scans the outcome is hard to predict, and a
    // mispredicted branch costs more than the comparisons saved
    return bool(int(min[0] <= o.max[0]) & int(o.min[0] <= max[0]) & int(min[1] <= o.max[1]) &
                int(o.min[1] <= max[1]) & int(min[2] <= o.max[2]) & int(o.min[2] <= max[2]));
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
        for(int i = 0; i < 3; ++i) {
          c.corner[i] = node.corner[i] + ((octant >> i) & 1 ? half : 0.0);
          c.loose.min[i] = c.corner[i] - loose_margin * half;
          c.loose.max[i] = c.corner[i] + half + loose_margin * half;
        }
        c.side = half;
        c.parent = n;
        child = std::int32_t(nodes_.size());
        nodes_[std::size_t(n)].child[octant] = child;
        nodes_.push_back(c); // invalidates `node`
      }
      n = child;
    }
    while(n > 0 && !within_loose_bounds(nodes_[std::size_t(n)], box))
      n = nodes_[std::size_t(n)].parent;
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
    if(nodes_.empty() || nodes_[0].count == 0)
      return;
    std::int32_t stack[8 * max_depth + 8];
    int top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const Node& node = nodes_[std::size_t(stack[--top])];
      for(const Item& item : node.items)
        if(item.box.overlaps(query))
          f(item.id);
      for(std::int32_t c : node.child)
        if(c >= 0 && nodes_[std::size_t(c)].count > 0 && nodes_[std::size_t(c)].loose.overlaps(query))
          stack[top++] = c;
    }
  }

private:
  static constexpr int max_depth = 40;
  // A box below the root has an extent of at most half its node's side and its centre
  // in the cell, so it lies within a quarter cell of it; the rest is room for rounding.
  static constexpr double loose_margin = 0.3;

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
    Box_3 loose;             // the cell grown by loose_margin cells (unused at the root)
    std::vector<Item> items;
  };

  struct Place
  {
    std::int32_t node = -1;
    std::uint32_t position = 0;
  };

  // A node's stored loose bounds hold the box: the query test on them is then exact.
  static bool within_loose_bounds(const Node& node, const Box_3& box)
  {
    for(int i = 0; i < 3; ++i)
      if(box.min[i] < node.loose.min[i] || node.loose.max[i] < box.max[i])
        return false;
    return true;
  }

  std::vector<Node> nodes_;
  std::vector<Place> place_;
  std::size_t size_ = 0;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_DYNAMIC_BOX_OCTREE_H
