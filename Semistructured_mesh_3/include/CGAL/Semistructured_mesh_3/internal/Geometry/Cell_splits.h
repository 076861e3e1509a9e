// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The admissible splits of each cell type into tetrahedra, in the vertex
// order of Hybrid_mesh_3. A split is admissible if it uses no new vertex;
// a cell is valid only if every tetrahedron of every admissible split is
// positive, so that whichever diagonal a neighbour or a solver picks on a
// quadrilateral face, the cell stays valid.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CELL_SPLITS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CELL_SPLITS_H

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// `Cell_splits<N>` lists the distinct tetrahedra of all admissible splits of a
/// cell of `N` vertices (`tetrahedron`, each positively oriented in a valid
/// cell) and each split as indices into that list (`split`).
template <int N> struct Cell_splits;

template <> struct Cell_splits<4>
{
  static constexpr int number_of_tetrahedra = 1;
  static constexpr int tetrahedron[1][4] = {{0, 1, 2, 3}};
  static constexpr int number_of_splits = 1;
  static constexpr int tetrahedra_per_split = 1;
  static constexpr int split[1][1] = {{0}};
  static constexpr const char* split_name[1] = {"the tetrahedron itself"};
};

// Pyramid (0,1,2,3; apex 4): the base is cut along one of its two diagonals.
template <> struct Cell_splits<5>
{
  static constexpr int number_of_tetrahedra = 4;
  static constexpr int tetrahedron[4][4] = {{0, 1, 2, 4}, {0, 2, 3, 4}, {0, 1, 3, 4}, {1, 2, 3, 4}};
  static constexpr int number_of_splits = 2;
  static constexpr int tetrahedra_per_split = 2;
  static constexpr int split[2][2] = {{0, 1}, {2, 3}};
  static constexpr const char* split_name[2] = {"base diagonal 0-2", "base diagonal 1-3"};
};

// Prism (bottom 0,1,2; top 3,4,5): each of the three quadrilaterals takes one
// diagonal; of the 8 choices, the two whose diagonals run around the prism
// head to tail admit no split without a new vertex (paper, Fig. 8). The six
// others cut off the tetrahedron (0,1,2,t), t a top vertex, and then the
// pyramid left over, whose base is the quadrilateral opposite t, along one
// of its diagonals.
template <> struct Cell_splits<6>
{
  static constexpr int number_of_tetrahedra = 15;
  static constexpr int tetrahedron[15][4] = {
    {0, 1, 2, 3}, {1, 4, 5, 3}, {1, 5, 2, 3}, {1, 4, 2, 3}, {4, 5, 2, 3}, // t = 3, base (1,4,5,2)
    {0, 1, 2, 4}, {2, 5, 3, 4}, {2, 3, 0, 4}, {2, 5, 0, 4}, {5, 3, 0, 4}, // t = 4, base (2,5,3,0)
    {0, 1, 2, 5}, {0, 3, 4, 5}, {0, 4, 1, 5}, {0, 3, 1, 5}, {3, 4, 1, 5}  // t = 5, base (0,3,4,1)
  };
  static constexpr int number_of_splits = 6;
  static constexpr int tetrahedra_per_split = 3;
  static constexpr int split[6][3] = {{0, 1, 2}, {0, 3, 4}, {5, 6, 7}, {5, 8, 9}, {10, 11, 12}, {10, 13, 14}};
  // The diagonals of the quadrilaterals (0,1,4,3), (1,2,5,4), (2,0,3,5).
  static constexpr const char* split_name[6] = {"diagonals 1-3, 1-5, 2-3", "diagonals 1-3, 2-4, 2-3",
                                                "diagonals 0-4, 2-4, 2-3", "diagonals 0-4, 2-4, 0-5",
                                                "diagonals 0-4, 1-5, 0-5", "diagonals 1-3, 1-5, 0-5"};
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_CELL_SPLITS_H
