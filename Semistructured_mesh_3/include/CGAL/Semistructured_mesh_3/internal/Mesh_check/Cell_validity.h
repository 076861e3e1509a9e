// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cell-validity check of check_mesh(): every cell classified by
// classify_cell() (Geometry/classify_cell.h), the inverted ones and the ones
// with an invalid split reported, and the split each valid cell is judged by.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_CELL_VALIDITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_CELL_VALIDITY_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/classify_cell.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <array>
#include <cstdint>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The split each cell is represented by in the geometric checks (an
/// all-positive one), or -1 if the cell is inverted or cannot be read.
struct Cell_validity_table
{
  std::vector<Cell_validity> validity; // by cell number
  std::vector<std::int8_t> positive_split;
};

/// Classifies every readable cell and reports the inverted ones and the ones
/// with an invalid split.
template <class Mesh>
Cell_validity_table check_cell_validity(const Mesh& mesh, const Element_status& status, Defect_collector& defects)
{
  using GT = typename Mesh::Geom_traits;
  const GT gt;
  const Cell_numbering numbering(mesh);
  Cell_validity_table table;
  table.validity.assign(numbering.number_of_cells(), Cell_validity::unknown);
  table.positive_split.assign(numbering.number_of_cells(), -1);

  for_each_cell_type([&](auto n) {
    constexpr int N = decltype(n)::value;
    using Splits = Cell_splits<N>;
    const auto& cells = mesh.template cells<N>();
    const auto classify = [&](std::size_t i) {
      std::array<const typename GT::Point_3*, N> p;
      for(int k = 0; k < N; ++k)
        p[k] = &mesh.point(cells[i].vertices[k]);
      return classify_cell<N>(p, gt);
    };
    // Each cell on its own, on all cores where TBB is; the defects then reported in order.
    for_each_index(0, cells.size(), [&](std::size_t i) {
      const std::size_t id = numbering.template id<N>(i);
      if(!status.cell_measurable(id))
        return;
      const Cell_validity_result r = classify(i);
      table.validity[id] = r.validity;
      table.positive_split[id] = std::int8_t(r.positive_split);
    }, true);
    for(std::size_t i = 0; i < cells.size(); ++i) {
      const std::size_t id = numbering.template id<N>(i);
      if(!status.cell_measurable(id) || table.validity[id] == Cell_validity::valid)
        continue;
      const Cell_validity_result r = classify(i);
      auto message = [&] {
        std::ostringstream out;
        const int* t = Splits::tetrahedron[r.bad_tetrahedron];
        out << describe_cell(mesh, cell_type_of(N), i);
        if(N == 4)
          out << ": orientation is " << orientation_name(r.bad_orientation);
        else {
          out << ": the split with " << Splits::split_name[r.bad_split] << " has the tetrahedron (local "
              << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << ") "
              << orientation_name(r.bad_orientation);
          if(r.validity == Cell_validity::invalid_split)
            out << ", while the split with " << Splits::split_name[r.positive_split] << " is positive";
          else
            out << "; no admissible split is positive";
        }
        return out.str();
      };
      defects.add(r.validity == Cell_validity::inverted ? Defect_kind::inverted_cell : Defect_kind::invalid_split,
                  message);
    }
  });
  return table;
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_CELL_VALIDITY_H
