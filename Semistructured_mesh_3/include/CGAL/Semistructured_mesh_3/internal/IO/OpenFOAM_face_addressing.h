// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OpenFOAM_face_addressing: the face-based description of a Hybrid_mesh_3
// that an OpenFOAM polyMesh stores. Every face is listed once with its owner
// cell (and its neighbour if it is internal), oriented so that its normal
// (right-hand rule) points out of the owner. OpenFOAM requires the internal
// faces first, in upper-triangular order (by owner, then by neighbour, with
// owner < neighbour), then the boundary faces, patch by patch.
//
// The faces are found by matching cell faces on their sorted vertex indices:
// a purely combinatorial decision, hence exact. The orientation is taken from
// the owner's outward local face table (Cell_faces), never computed.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_OPENFOAM_FACE_ADDRESSING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_OPENFOAM_FACE_ADDRESSING_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

struct OpenFOAM_face_addressing
{
  /// Vertices of each face (3 or 4; a triangle has `size == 3`).
  struct Face
  {
    std::array<Vertex_index, 4> vertices;
    int size;
  };
  std::vector<Face> faces;
  /// Owner cell of each face.
  std::vector<std::size_t> owner;
  /// Neighbour cell of each internal face (the first `neighbour.size()` faces).
  std::vector<std::size_t> neighbour;
  /// For each patch id: the first face of its block and its number of faces.
  std::vector<std::size_t> patch_start, patch_size;
  std::size_t number_of_cells = 0;

  std::size_t number_of_internal_faces() const { return neighbour.size(); }
};

/// The OpenFOAM cell index of the cells of `mesh`: tetrahedra first, then
/// pyramids, then prisms, each in the order of the mesh.
template <class GT> std::size_t OpenFOAM_first_cell(const Hybrid_mesh_3<GT>& mesh, int vertices_per_cell)
{
  if(vertices_per_cell == 4)
    return 0;
  if(vertices_per_cell == 5)
    return mesh.tetrahedra().size();
  return mesh.tetrahedra().size() + mesh.pyramids().size();
}

inline std::string describe_face_vertices(const std::array<Vertex_index, 4>& vertices, int size)
{
  std::string text = "(";
  for(int i = 0; i < size; ++i)
    text += (i ? " " : "") + std::to_string(vertices[std::size_t(i)]);
  return text + ")";
}

/// Builds the face addressing of `mesh`.
/// \throws Input_error naming the face and the cells at fault if a cell face
/// is shared by more than two cells, a face bounds one cell but carries no
/// patch (an unassigned boundary face), a boundary face lies on no cell or
/// between two cells, or a boundary face is given twice.
template <class GT> OpenFOAM_face_addressing make_OpenFOAM_face_addressing(const Hybrid_mesh_3<GT>& mesh)
{
  constexpr Vertex_index none = std::numeric_limits<Vertex_index>::max();
  using Key = std::array<Vertex_index, 4>;
  auto sorted_key = [&](const std::array<Vertex_index, 4>& vertices, int size) {
    Key key{none, none, none, none};
    std::copy(vertices.begin(), vertices.begin() + size, key.begin());
    // Insertion sort of at most four indices (std::sort on a runtime size this
    // small draws a spurious -Warray-bounds from GCC 12).
    for(int i = 1; i < size; ++i)
      for(int j = i; j > 0 && key[std::size_t(j - 1)] > key[std::size_t(j)]; --j)
        std::swap(key[std::size_t(j - 1)], key[std::size_t(j)]);
    return key;
  };

  // Every local face of every cell, oriented out of its cell.
  struct Cell_face
  {
    Key key;
    std::size_t cell;
    std::array<Vertex_index, 4> vertices;
    int size;
  };
  std::vector<Cell_face> cell_faces;
  cell_faces.reserve(4 * mesh.tetrahedra().size() + 5 * (mesh.pyramids().size() + mesh.prisms().size()));
  auto add_cell_faces = [&](const auto& cells) {
    using Cell = typename std::decay_t<decltype(cells)>::value_type;
    constexpr int N = int(std::tuple_size<decltype(Cell::vertices)>::value);
    using Faces = Cell_faces<N>;
    const std::size_t first = OpenFOAM_first_cell(mesh, N);
    for(std::size_t c = 0; c < cells.size(); ++c)
      for(int lf = 0; lf < Faces::number_of_faces; ++lf) {
        Cell_face f;
        f.size = Faces::face[lf][3] < 0 ? 3 : 4;
        f.vertices = {none, none, none, none};
        for(int i = 0; i < f.size; ++i)
          f.vertices[std::size_t(i)] = cells[c].vertices[std::size_t(Faces::face[lf][i])];
        f.key = sorted_key(f.vertices, f.size);
        f.cell = first + c;
        cell_faces.push_back(f);
      }
  };
  add_cell_faces(mesh.tetrahedra());
  add_cell_faces(mesh.pyramids());
  add_cell_faces(mesh.prisms());
  std::sort(cell_faces.begin(), cell_faces.end(), [](const Cell_face& a, const Cell_face& b) {
    return std::tie(a.key, a.cell) < std::tie(b.key, b.cell);
  });

  // The boundary faces of the mesh, with their patch, sorted by key.
  struct Patch_face
  {
    Key key;
    Patch_id patch;
    std::size_t index; // triangles first, then quadrilaterals
  };
  std::vector<Patch_face> patch_faces;
  patch_faces.reserve(mesh.number_of_boundary_faces());
  auto add_patch_faces = [&](const auto& faces, std::size_t offset) {
    for(std::size_t f = 0; f < faces.size(); ++f) {
      std::array<Vertex_index, 4> vertices{none, none, none, none};
      const int size = int(faces[f].vertices.size());
      std::copy(faces[f].vertices.begin(), faces[f].vertices.end(), vertices.begin());
      patch_faces.push_back({sorted_key(vertices, size), faces[f].patch, offset + f});
    }
  };
  add_patch_faces(mesh.boundary_triangles(), 0);
  add_patch_faces(mesh.boundary_quadrilaterals(), mesh.boundary_triangles().size());
  std::sort(patch_faces.begin(), patch_faces.end(), [](const Patch_face& a, const Patch_face& b) {
    return std::tie(a.key, a.index) < std::tie(b.key, b.index);
  });
  const std::size_t number_of_triangles = mesh.boundary_triangles().size();
  auto describe_patch_face = [&](const Patch_face& f) {
    const bool triangle = f.index < number_of_triangles;
    return std::string(triangle ? "boundary triangle " : "boundary quadrilateral ") +
           std::to_string(triangle ? f.index : f.index - number_of_triangles) + " " +
           describe_face_vertices(f.key, triangle ? 3 : 4) + " on patch '" + mesh.patch_name(f.patch) + "'";
  };
  for(std::size_t i = 1; i < patch_faces.size(); ++i)
    if(patch_faces[i].key == patch_faces[i - 1].key)
      throw Input_error("write_OpenFOAM: " + describe_patch_face(patch_faces[i]) + " repeats " +
                        describe_patch_face(patch_faces[i - 1]));

  struct Internal_face
  {
    std::size_t owner, neighbour;
    Key key;
    std::size_t slot; // in cell_faces: the owner's face
  };
  struct Boundary_face_slot
  {
    Patch_id patch;
    std::size_t owner;
    std::size_t index; // in the mesh's boundary faces
    std::size_t slot;
  };
  std::vector<Internal_face> internal_faces;
  std::vector<Boundary_face_slot> boundary_faces;
  std::vector<bool> patch_face_used(patch_faces.size(), false);
  auto find_patch_face = [&](const Key& key) -> std::size_t {
    auto it = std::lower_bound(patch_faces.begin(), patch_faces.end(), key,
                               [](const Patch_face& f, const Key& k) { return f.key < k; });
    return it != patch_faces.end() && it->key == key ? std::size_t(it - patch_faces.begin()) : patch_faces.size();
  };

  for(std::size_t begin = 0; begin < cell_faces.size();) {
    std::size_t end = begin + 1;
    while(end < cell_faces.size() && cell_faces[end].key == cell_faces[begin].key)
      ++end;
    const Cell_face& first = cell_faces[begin];
    const std::string face = describe_face_vertices(first.key, first.size);
    const std::size_t on_patch = find_patch_face(first.key);
    if(end - begin > 2)
      throw Input_error("write_OpenFOAM: face " + face + " is shared by " + std::to_string(end - begin) +
                        " cells (cells " + std::to_string(first.cell) + ", " +
                        std::to_string(cell_faces[begin + 1].cell) + ", " + std::to_string(cell_faces[begin + 2].cell) +
                        "): the mesh is not conforming");
    if(end - begin == 2) {
      if(on_patch != patch_faces.size())
        throw Input_error("write_OpenFOAM: " + describe_patch_face(patch_faces[on_patch]) +
                          " lies between cells " + std::to_string(first.cell) + " and " +
                          std::to_string(cell_faces[begin + 1].cell) + ": OpenFOAM has no interior patches");
      if(first.cell == cell_faces[begin + 1].cell)
        throw Input_error("write_OpenFOAM: cell " + std::to_string(first.cell) + " has the face " + face + " twice");
      internal_faces.push_back({first.cell, cell_faces[begin + 1].cell, first.key, begin});
    } else {
      if(on_patch == patch_faces.size())
        throw Input_error("write_OpenFOAM: face " + face + " of cell " + std::to_string(first.cell) +
                          " bounds no other cell and is on no patch (an unassigned boundary face)");
      patch_face_used[on_patch] = true;
      boundary_faces.push_back({patch_faces[on_patch].patch, first.cell, patch_faces[on_patch].index, begin});
    }
    begin = end;
  }
  for(std::size_t i = 0; i < patch_faces.size(); ++i)
    if(!patch_face_used[i])
      throw Input_error("write_OpenFOAM: " + describe_patch_face(patch_faces[i]) + " is not a face of any cell");

  // Upper-triangular order: by owner, then by neighbour (the key breaks the tie
  // of two faces between the same cells, for a deterministic file).
  std::sort(internal_faces.begin(), internal_faces.end(), [](const Internal_face& a, const Internal_face& b) {
    return std::tie(a.owner, a.neighbour, a.key) < std::tie(b.owner, b.neighbour, b.key);
  });
  // Patch by patch; inside a patch, in the order of the mesh's boundary faces.
  std::sort(boundary_faces.begin(), boundary_faces.end(), [](const Boundary_face_slot& a, const Boundary_face_slot& b) {
    return std::tie(a.patch, a.index) < std::tie(b.patch, b.index);
  });

  OpenFOAM_face_addressing result;
  result.number_of_cells = mesh.number_of_cells();
  const std::size_t number_of_faces = internal_faces.size() + boundary_faces.size();
  result.faces.reserve(number_of_faces);
  result.owner.reserve(number_of_faces);
  result.neighbour.reserve(internal_faces.size());
  for(const Internal_face& f : internal_faces) {
    const Cell_face& owned = cell_faces[f.slot]; // the smaller cell index comes first in the sorted group
    result.faces.push_back({owned.vertices, owned.size});
    result.owner.push_back(f.owner);
    result.neighbour.push_back(f.neighbour);
  }
  result.patch_start.assign(mesh.number_of_patches(), 0);
  result.patch_size.assign(mesh.number_of_patches(), 0);
  for(std::size_t p = 0, next = 0; p < mesh.number_of_patches(); ++p) {
    result.patch_start[p] = internal_faces.size() + next;
    while(next < boundary_faces.size() && std::size_t(boundary_faces[next].patch) == p)
      ++next, ++result.patch_size[p];
  }
  for(const Boundary_face_slot& f : boundary_faces) {
    const Cell_face& owned = cell_faces[f.slot];
    result.faces.push_back({owned.vertices, owned.size});
    result.owner.push_back(f.owner);
  }
  return result;
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_OPENFOAM_FACE_ADDRESSING_H
