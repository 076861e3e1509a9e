// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The combinatorics of a soup of polygons known by vertex indices: how often,
// and in which direction, each edge is used, and whether the triangles around
// each vertex form one fan. A closed, oriented, manifold surface uses every
// edge twice in opposite directions and has one fan per vertex. The input
// validation, the check of the interior front, the fill's front check and
// check_mesh() (boundary closure) all ask these questions; each words its own
// message from the answers. Sorting makes every query O(n log n).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_SOUP_TOPOLOGY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_SOUP_TOPOLOGY_H

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The uses of the edges of a soup of polygons, sorted so that the uses of
/// one edge are consecutive, in the order of their faces.
template <class Index>
class Soup_edge_uses
{
public:
  struct Use
  {
    Index low, high;  // the edge's end points, low < high
    std::size_t face; // the caller's face key
    bool forward;     // the face runs along the edge from low to high
    bool operator<(const Use& o) const { return std::tie(low, high, face) < std::tie(o.low, o.high, o.face); }
  };

  Soup_edge_uses() = default;

  /// The uses of the edges of `polygons`, face `i` with key `i`.
  template <class Polygons>
  explicit Soup_edge_uses(const Polygons& polygons)
  {
    std::size_t face = 0;
    for(const auto& polygon : polygons)
      add(polygon, face++);
    sort();
  }

  /// Adds the edges of `polygon` (any number of vertices, in order) as used by face `face`.
  template <class Polygon>
  void add(const Polygon& polygon, std::size_t face)
  {
    const std::size_t n = std::size(polygon);
    for(std::size_t k = 0; k < n; ++k) {
      const Index a = Index(polygon[k]), b = Index(polygon[(k + 1) % n]);
      uses_.push_back(Use{(std::min)(a, b), (std::max)(a, b), face, a < b});
    }
  }

  void reserve(std::size_t n) { uses_.reserve(n); }
  void sort() { std::sort(uses_.begin(), uses_.end()); }

  /// Calls `visit(first, last)` once per edge with the range of its uses.
  template <class Visit>
  void for_each_edge(Visit visit) const
  {
    for(std::size_t begin = 0, end = 0; begin < uses_.size(); begin = end) {
      end = begin + 1;
      while(end < uses_.size() && uses_[end].low == uses_[begin].low && uses_[end].high == uses_[begin].high)
        ++end;
      visit(uses_.data() + begin, uses_.data() + end);
    }
  }

  const std::vector<Use>& uses() const { return uses_; }

private:
  std::vector<Use> uses_;
};

/// A vertex around which the triangles form more than one fan.
struct Pinched_vertex
{
  std::size_t vertex;
  std::size_t fans;
  std::size_t triangle; // the first triangle (by index) at the vertex
};

/// The vertices of `triangles` (arrays of three indices) whose triangles fall
/// into several fans when triangles are joined across the edges at the vertex
/// that `edges` (the uses of these triangles' edges, face key = index) shows
/// used exactly twice. In increasing vertex order.
template <class Triangles, class Index>
std::vector<Pinched_vertex> pinched_vertices(const Triangles& triangles, const Soup_edge_uses<Index>& edges)
{
  std::size_t n = 0;
  for(const auto& t : triangles)
    for(const auto v : t)
      n = (std::max)(n, std::size_t(v) + 1);
  // The incidences (v, t) grouped by vertex, in triangle order.
  std::vector<std::size_t> first(n + 1, 0);
  for(const auto& t : triangles)
    for(const auto v : t)
      ++first[std::size_t(v) + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<std::size_t> incident(first[n]), fill(first.begin(), first.end() - 1);
  std::size_t index = 0;
  for(const auto& t : triangles) {
    for(const auto v : t)
      incident[fill[std::size_t(v)]++] = index;
    ++index;
  }
  std::vector<std::size_t> parent(incident.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&](std::size_t i) {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto slot = [&](std::size_t v, std::size_t t) {
    return std::size_t(std::lower_bound(incident.begin() + std::ptrdiff_t(first[v]),
                                        incident.begin() + std::ptrdiff_t(first[v + 1]), t) -
                       incident.begin());
  };
  edges.for_each_edge([&](const auto* use, const auto* end) {
    if(end - use != 2)
      return;
    for(const std::size_t v : {std::size_t(use[0].low), std::size_t(use[0].high)})
      parent[root(slot(v, use[0].face))] = root(slot(v, use[1].face));
  });
  std::vector<Pinched_vertex> pinched;
  for(std::size_t v = 0; v < n; ++v) {
    std::size_t fans = 0;
    for(std::size_t k = first[v]; k < first[v + 1]; ++k)
      fans += root(k) == k ? 1 : 0;
    if(fans > 1)
      pinched.push_back(Pinched_vertex{v, fans, incident[first[v]]});
  }
  return pinched;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_SOUP_TOPOLOGY_H
