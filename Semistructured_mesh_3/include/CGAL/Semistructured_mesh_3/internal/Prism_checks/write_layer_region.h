// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the checked layers back into the stack: the cells, and the closed
// boundary of the layer region: the wall triangles under the columns that
// keep a cell, the side faces on the patches the layers slide on (clamped
// like the cells: a quadrilateral, a triangle or nothing), and the top of
// each column (its nodes at their heights) in the top patch, which are also
// the new `top_triangles`. The vertices no face uses are dropped, so that
// the mesh passes check_mesh(); the old numbering maps to the new one.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_WRITE_LAYER_REGION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_WRITE_LAYER_REGION_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

struct Region_numbering
{
  std::vector<std::int64_t> new_index;  // by stack vertex number, -1 if dropped
  std::vector<char> column_has_cells;   // by column
};

template <class K>
Region_numbering write_layer_region(Layer_stack<K>& stack, const std::vector<Column>& columns,
                                    const std::vector<Patch_id>& column_patch, const std::vector<Layer_cell>& cells,
                                    const Stack_numbering& numbering)
{
  const Hybrid_mesh_3<K>& old = stack.mesh;
  const int top = stack.number_of_layers;
  Region_numbering region;
  region.column_has_cells.assign(columns.size(), 0);
  for(const Layer_cell& c : cells)
    region.column_has_cells[c.column] = 1;

  struct Face
  {
    std::array<Vertex_index, 4> v;
    int size;
    Patch_id patch;
  };
  std::vector<Face> faces;
  for(std::size_t c = 0; c < columns.size(); ++c) {
    if(!region.column_has_cells[c])
      continue;
    const auto& node = columns[c].node;
    faces.push_back(Face{{{numbering.vertex(node[0], 0), numbering.vertex(node[2], 0), numbering.vertex(node[1], 0), 0}},
                         3, column_patch[c]});
    faces.push_back(Face{{{numbering.clamped(node[0], top), numbering.clamped(node[1], top),
                           numbering.clamped(node[2], top), 0}},
                         3, stack.top_patch});
  }
  for(const auto& q : old.boundary_quadrilaterals()) {
    Face f{{}, 0, q.patch};
    for(Vertex_index v : q.vertices) {
      const Vertex_index clamped = numbering.clamped(v);
      if(f.size == 0 || f.v[std::size_t(f.size - 1)] != clamped)
        f.v[std::size_t(f.size++)] = clamped;
    }
    if(f.size > 1 && f.v[std::size_t(f.size - 1)] == f.v[0])
      --f.size;
    if(f.size >= 3)
      faces.push_back(f);
  }

  region.new_index.assign(old.number_of_vertices(), -1);
  for(const Layer_cell& c : cells)
    for(int k = 0; k < c.size; ++k)
      region.new_index[c.vertices[std::size_t(k)]] = 0;
  for(const Face& f : faces)
    for(int k = 0; k < f.size; ++k)
      region.new_index[f.v[std::size_t(k)]] = 0;
  Hybrid_mesh_3<K> mesh;
  mesh.patch_names() = old.patch_names();
  for(std::size_t v = 0; v < region.new_index.size(); ++v)
    if(region.new_index[v] == 0)
      region.new_index[v] = std::int64_t(mesh.add_vertex(old.point(Vertex_index(v))));
  const auto at = [&](Vertex_index v) { return Vertex_index(region.new_index[v]); };

  for(const Layer_cell& c : cells) {
    const auto& v = c.vertices;
    if(c.size == 6)
      mesh.add_prism({{at(v[0]), at(v[1]), at(v[2]), at(v[3]), at(v[4]), at(v[5])}}, Cell_region::boundary_layer,
                     c.layer);
    else if(c.size == 5)
      mesh.add_pyramid(at(v[0]), at(v[1]), at(v[2]), at(v[3]), at(v[4]), Cell_region::boundary_layer, c.layer);
    else
      mesh.add_tetrahedron(at(v[0]), at(v[1]), at(v[2]), at(v[3]), Cell_region::boundary_layer, c.layer);
  }
  stack.top_triangles.clear();
  for(const Face& f : faces) {
    if(f.size == 4)
      mesh.add_boundary_quadrilateral(at(f.v[0]), at(f.v[1]), at(f.v[2]), at(f.v[3]), f.patch);
    else {
      mesh.add_boundary_triangle(at(f.v[0]), at(f.v[1]), at(f.v[2]), f.patch);
      if(f.patch == stack.top_patch)
        stack.top_triangles.push_back({{at(f.v[0]), at(f.v[1]), at(f.v[2])}});
    }
  }
  stack.mesh = std::move(mesh);
  return region;
}

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_WRITE_LAYER_REGION_H
