// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The validity of one cell, decided exactly: a tetrahedron must be positive;
// a pyramid or a prism must have every tetrahedron of every admissible split
// positive (CGAL::orientation, an exact filtered predicate).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_CELL_VALIDITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_CELL_VALIDITY_H

#include <CGAL/Semistructured_mesh_3/internal/Cell_splits.h>
#include <CGAL/Semistructured_mesh_3/internal/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_elements.h>

#include <array>
#include <cstdint>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

enum class Cell_validity : std::uint8_t {
  valid,         ///< every tetrahedron of every admissible split is positive
  invalid_split, ///< some admissible split is all positive, another is not
  inverted,      ///< no admissible split is all positive
  unknown        ///< not decided: the cell cannot be read (bad index or coordinate)
};

/// The verdict on one cell, with the evidence for the message.
struct Cell_validity_result
{
  Cell_validity validity = Cell_validity::valid;
  int positive_split = -1;  ///< an all-positive split, if any
  int bad_split = -1;       ///< a split with a non-positive tetrahedron, if any
  int bad_tetrahedron = -1; ///< that tetrahedron (index in Cell_splits<N>::tetrahedron)
  Orientation bad_orientation = POSITIVE;
};

/// Classifies the cell with vertex points `p` (in the order of Hybrid_mesh_3).
template <int N, class GT>
Cell_validity_result classify_cell(const std::array<const typename GT::Point_3*, N>& p, const GT& gt)
{
  using Splits = Cell_splits<N>;
  const auto orientation = gt.orientation_3_object();
  std::array<Orientation, Splits::number_of_tetrahedra> orientations;
  for(int t = 0; t < Splits::number_of_tetrahedra; ++t) {
    const int* v = Splits::tetrahedron[t];
    orientations[t] = orientation(*p[v[0]], *p[v[1]], *p[v[2]], *p[v[3]]);
  }
  Cell_validity_result result;
  for(int s = 0; s < Splits::number_of_splits; ++s) {
    bool all_positive = true;
    for(int k = 0; k < Splits::tetrahedra_per_split; ++k) {
      const int t = Splits::split[s][k];
      if(orientations[t] != POSITIVE) {
        all_positive = false;
        if(result.bad_split < 0) {
          result.bad_split = s;
          result.bad_tetrahedron = t;
          result.bad_orientation = orientations[t];
        }
        break;
      }
    }
    if(all_positive && result.positive_split < 0)
      result.positive_split = s;
  }
  if(result.bad_split < 0)
    result.validity = Cell_validity::valid;
  else if(result.positive_split >= 0)
    result.validity = Cell_validity::invalid_split;
  else
    result.validity = Cell_validity::inverted;
  return result;
}

inline const char* orientation_name(Orientation o)
{
  return o == POSITIVE ? "POSITIVE" : (o == NEGATIVE ? "NEGATIVE" : "COPLANAR (flat)");
}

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
    for(std::size_t i = 0; i < cells.size(); ++i) {
      const std::size_t id = numbering.template id<N>(i);
      if(!status.cell_measurable(id))
        continue;
      std::array<const typename GT::Point_3*, N> p;
      for(int k = 0; k < N; ++k)
        p[k] = &mesh.point(cells[i].vertices[k]);
      const Cell_validity_result r = classify_cell<N>(p, gt);
      table.validity[id] = r.validity;
      table.positive_split[id] = std::int8_t(r.positive_split);
      if(r.validity == Cell_validity::valid)
        continue;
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

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_CELL_VALIDITY_H
