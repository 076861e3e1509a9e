// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Gmsh element types the reader has to know: the five linear ones it reads,
// the points and lines (of any order) it skips -- it must know their node
// counts to step over them, in binary files above all -- and the common
// higher-order and hexahedral types, so that refusing them names them.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_ELEMENT_TYPES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_ELEMENT_TYPES_H

#include <cstdint>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

struct Gmsh_element_type
{
  int code;      // Gmsh's element type number
  int dimension; // 0 point, 1 line, 2 face, 3 cell
  int number_of_nodes;
  bool read; // a linear triangle, quadrangle, tetrahedron, pyramid or prism
  const char* name;
};

/// The entry of `code`, or nullptr if the reader does not know it.
inline const Gmsh_element_type* find_gmsh_element_type(std::int64_t code)
{
  static const Gmsh_element_type table[] = {
      {1, 1, 2, false, "2-node line"},
      {2, 2, 3, true, "3-node triangle"},
      {3, 2, 4, true, "4-node quadrangle"},
      {4, 3, 4, true, "4-node tetrahedron"},
      {5, 3, 8, false, "8-node hexahedron"},
      {6, 3, 6, true, "6-node prism"},
      {7, 3, 5, true, "5-node pyramid"},
      {8, 1, 3, false, "3-node second-order line"},
      {9, 2, 6, false, "6-node second-order triangle"},
      {10, 2, 9, false, "9-node second-order quadrangle"},
      {11, 3, 10, false, "10-node second-order tetrahedron"},
      {12, 3, 27, false, "27-node second-order hexahedron"},
      {13, 3, 18, false, "18-node second-order prism"},
      {14, 3, 14, false, "14-node second-order pyramid"},
      {15, 0, 1, false, "1-node point"},
      {16, 2, 8, false, "8-node second-order quadrangle"},
      {17, 3, 20, false, "20-node second-order hexahedron"},
      {18, 3, 15, false, "15-node second-order prism"},
      {19, 3, 13, false, "13-node second-order pyramid"},
      {20, 2, 9, false, "9-node third-order incomplete triangle"},
      {21, 2, 10, false, "10-node third-order triangle"},
      {22, 2, 12, false, "12-node fourth-order incomplete triangle"},
      {23, 2, 15, false, "15-node fourth-order triangle"},
      {24, 2, 15, false, "15-node fifth-order incomplete triangle"},
      {25, 2, 21, false, "21-node fifth-order triangle"},
      {26, 1, 4, false, "4-node third-order line"},
      {27, 1, 5, false, "5-node fourth-order line"},
      {28, 1, 6, false, "6-node fifth-order line"},
      {29, 3, 20, false, "20-node third-order tetrahedron"},
      {30, 3, 35, false, "35-node fourth-order tetrahedron"},
      {31, 3, 56, false, "56-node fifth-order tetrahedron"},
      {62, 1, 7, false, "7-node sixth-order line"},
      {63, 1, 8, false, "8-node seventh-order line"},
      {64, 1, 9, false, "9-node eighth-order line"},
      {65, 1, 10, false, "10-node ninth-order line"},
      {66, 1, 11, false, "11-node tenth-order line"},
      {92, 3, 64, false, "64-node third-order hexahedron"},
      {93, 3, 125, false, "125-node fourth-order hexahedron"},
  };
  for(const Gmsh_element_type& type : table)
    if(type.code == code)
      return &type;
  return nullptr;
}

/// The most nodes of an element the reader steps over or reads.
constexpr int max_gmsh_nodes_per_element = 125;

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_GMSH_ELEMENT_TYPES_H
