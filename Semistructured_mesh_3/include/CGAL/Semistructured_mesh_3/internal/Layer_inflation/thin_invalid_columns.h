// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The last pass of the automatic thickness field: the prisms are built and
// checked exactly (every tetrahedron of every admissible split positive, as
// check_mesh() judges them); a column with an invalid prism whose first
// prism is valid is thinned, its neighbours follow through the gradient
// limit, and the changed columns are checked again. Where even the first
// prism is invalid, thinning cannot help: that column is left to the prism
// removal stage.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_THIN_INVALID_COLUMNS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_THIN_INVALID_COLUMNS_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Cell_splits.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/classify_cell.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/thickness_field.h>

#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

/// The first invalid layer (1..N) of the column over the prism bottom
/// `bottom` (node indices in prism order), or 0 if all are valid. Each
/// node's column holds N + 1 points (its top repeated above `node_layers`);
/// the cells are those of the collapse above a node's top (a prism, a
/// pyramid or a tetrahedron), as `Layer_stack` describes.
template <class K>
int first_invalid_layer(const std::vector<std::vector<typename K::Point_3>>& columns,
                        const std::vector<int>& node_layers, const std::array<std::size_t, 3>& bottom)
{
  const std::size_t n = columns.size();
  const int layers = int(columns[bottom[0]].size()) - 1;
  const Stack_numbering numbering{n, &node_layers};
  const auto point = [&](Vertex_index v) -> const typename K::Point_3& {
    return columns[std::size_t(v) % n][std::size_t(v) / n];
  };
  for(int k = 1; k <= layers; ++k) {
    const Layer_cell cell = collapsed_cell(Column{bottom}, 0, k, numbering);
    if(cell.size == 0)
      break; // above the column
    // the check's own verdict (classify_cell): every tetrahedron of every admissible split positive
    const auto valid_as = [&](auto size) {
      constexpr int N = decltype(size)::value;
      std::array<const typename K::Point_3*, N> p;
      for(int i = 0; i < N; ++i)
        p[std::size_t(i)] = &point(cell.vertices[std::size_t(i)]);
      return classify_cell<N, K>(p, K()).validity == Cell_validity::valid;
    };
    const bool valid = cell.size == 6   ? valid_as(std::integral_constant<int, 6>())
                       : cell.size == 5 ? valid_as(std::integral_constant<int, 5>())
                                        : valid_as(std::integral_constant<int, 4>());
    if(!valid)
      return k;
  }
  return 0;
}

/// Thins `thickness` until every column whose first prism is valid is valid
/// (or `max_rounds` rounds); `make_column(i)` gives node i's points for its
/// current thickness (N + 1 of them, see `first_invalid_layer()`). `bottoms`
/// are the prism bottoms, `node_faces[i]` the bottoms around node i. Returns
/// the columns.
template <class K, class MakeColumn>
std::vector<std::vector<typename K::Point_3>>
thin_invalid_columns(const std::vector<typename K::Point_3>& wall, const std::vector<std::array<std::size_t, 3>>& bottoms,
                     const std::vector<std::vector<std::size_t>>& node_faces,
                     const std::vector<std::vector<std::size_t>>& neighbors, double gradient, double factor,
                     int max_rounds, const MakeColumn& make_column, const std::vector<int>& node_layers,
                     std::vector<double>& thickness)
{
  const std::size_t n = wall.size();
  std::vector<std::vector<typename K::Point_3>> columns(n);
  for(std::size_t i = 0; i < n; ++i)
    columns[i] = make_column(i);
  std::vector<std::size_t> to_check(bottoms.size());
  for(std::size_t f = 0; f < bottoms.size(); ++f)
    to_check[f] = f;
  std::vector<char> marked(n, 0), face_marked(bottoms.size(), 0);
  for(int round = 0; round < max_rounds && !to_check.empty(); ++round) {
    std::vector<std::size_t> thin;
    for(std::size_t f : to_check) {
      const int bad = first_invalid_layer<K>(columns, node_layers, bottoms[f]);
      if(bad > 1) // a bad first layer is a normal problem, not a thickness one
        for(std::size_t v : bottoms[f])
          if(!marked[v]) {
            marked[v] = 1;
            thin.push_back(v);
          }
    }
    if(thin.empty())
      break;
    const std::vector<double> before = thickness;
    for(std::size_t v : thin) {
      thickness[v] *= factor;
      marked[v] = 0;
    }
    limit_gradient<K>(wall, neighbors, gradient, thickness);
    to_check.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(thickness[i] != before[i]) {
        columns[i] = make_column(i);
        for(std::size_t f : node_faces[i])
          if(!face_marked[f]) {
            face_marked[f] = 1;
            to_check.push_back(f);
          }
      }
    for(std::size_t f : to_check)
      face_marked[f] = 0;
    std::sort(to_check.begin(), to_check.end());
  }
  return columns;
}

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_THIN_INVALID_COLUMNS_H
