// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's two loops that grow the deletion tags by rings of neighbours
// (section III): the tags go from the cells to their nodes, then back from
// the nodes to every cell around them; each pass adds one ring. A tag here
// is the lowest rejected layer of a column: the cells from that layer up go.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_GROW_TAGS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_GROW_TAGS_H

#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

/// `tag[c]`: the lowest rejected layer of column `c` (above the top if
/// none). Grows the tags by `rings` rings of columns through their nodes:
/// a column sharing a node with a tagged column loses the same layers.
inline void grow_tags(const std::vector<Column>& columns, std::size_t number_of_nodes, int rings, std::vector<int>& tag)
{
  const int none = (std::numeric_limits<int>::max)();
  std::vector<int> node_tag(number_of_nodes);
  for(int ring = 0; ring < rings; ++ring) {
    std::fill(node_tag.begin(), node_tag.end(), none);
    for(std::size_t c = 0; c < columns.size(); ++c)
      for(std::size_t v : columns[c].node)
        node_tag[v] = (std::min)(node_tag[v], tag[c]);
    for(std::size_t c = 0; c < columns.size(); ++c)
      for(std::size_t v : columns[c].node)
        tag[c] = (std::min)(tag[c], node_tag[v]);
  }
}

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_GROW_TAGS_H
