// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The validity of one cell, decided exactly: a tetrahedron must be positive;
// a pyramid or a prism must have every tetrahedron of every admissible split
// positive (CGAL::orientation, an exact filtered predicate). The one rule of
// cell validity: the mesh check, the prism checks and the layer thinning all
// judge a cell by classify_cell().

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CLASSIFY_CELL_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CLASSIFY_CELL_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Cell_splits.h>

#include <CGAL/enum.h>

#include <array>
#include <cstdint>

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

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CLASSIFY_CELL_H
