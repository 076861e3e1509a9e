// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A structured hybrid mesh of a box, made directly in code: prism layers on the
// floor, tetrahedra above. It is the package's smallest complete example of a
// boundary-layer mesh, used by the demo of the command-line program, by the
// writers' round trips and by the outside-judge (OpenFOAM) test.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_MAKE_LAYERED_BOX_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_MAKE_LAYERED_BOX_MESH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// Options of `make_layered_box_mesh()`.
struct Layered_box_options
{
  double length_x = 2.0, length_y = 1.0, length_z = 1.0; ///< box size
  int cells_x = 8, cells_y = 4;                          ///< floor grid (each square is two triangles)
  int cells_z = 4;                                       ///< tetrahedral hexahedra above the layers
  int layers = 5;                                        ///< prism layers on the floor
  double first_layer_height = 0.01;                      ///< height of the layer at the wall
  double growth_ratio = 1.2;                             ///< height ratio of consecutive layers
};

/// Builds the box `[0,lx]x[0,ly]x[0,lz]` with `layers` prism layers on its
/// floor and tetrahedra above (each hexahedron of a structured grid split in
/// six along its main diagonal, so the diagonals of shared faces agree).
/// Patches: `floor` (the wall), `ceiling`, `inlet` (x = 0), `outlet` (x = lx),
/// `front` (y = 0), `back` (y = ly).
template <class GT = Exact_predicates_inexact_constructions_kernel>
Hybrid_mesh_3<GT> make_layered_box_mesh(const Layered_box_options& o = Layered_box_options())
{
  using Mesh = Hybrid_mesh_3<GT>;
  using Point = typename Mesh::Point_3;
  if(!(o.length_x > 0 && o.length_y > 0 && o.length_z > 0))
    throw Input_error("make_layered_box_mesh: box lengths must be positive");
  if(o.cells_x < 1 || o.cells_y < 1 || o.cells_z < 1 || o.layers < 0)
    throw Input_error("make_layered_box_mesh: cell counts must be at least 1 (layers at least 0)");
  if(!(o.growth_ratio >= 1.0 && o.growth_ratio <= 5.0))
    throw Input_error("make_layered_box_mesh: growth ratio must lie in [1, 5]");
  if(!(o.first_layer_height > 0))
    throw Input_error("make_layered_box_mesh: first layer height must be positive");

  // z of every level: the prism layers, then a uniform spacing above them.
  std::vector<double> z{0.0};
  double h = o.first_layer_height;
  for(int k = 0; k < o.layers; ++k, h *= o.growth_ratio)
    z.push_back(z.back() + h);
  if(z.back() >= o.length_z)
    throw Input_error("make_layered_box_mesh: the prism layers (" + std::to_string(z.back()) +
                      ") are thicker than the box (" + std::to_string(o.length_z) + ")");
  const double z_top = z.back();
  for(int k = 1; k <= o.cells_z; ++k)
    z.push_back(z_top + (o.length_z - z_top) * k / o.cells_z);

  Mesh mesh;
  const int nx = o.cells_x + 1, ny = o.cells_y + 1, nz = int(z.size());
  auto vid = [&](int i, int j, int k) { return Vertex_index((k * ny + j) * nx + i); };
  for(int k = 0; k < nz; ++k)
    for(int j = 0; j < ny; ++j)
      for(int i = 0; i < nx; ++i)
        mesh.add_vertex(Point(o.length_x * i / o.cells_x, o.length_y * j / o.cells_y, z[k]));

  for(int k = 0; k < o.layers; ++k)
    for(int j = 0; j < o.cells_y; ++j)
      for(int i = 0; i < o.cells_x; ++i) {
        // two triangles per square, split along (i,j)-(i+1,j+1), counterclockwise from above
        const int tri[2][3][2] = {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 1}, {0, 1}}};
        for(const auto& t : tri) {
          std::array<Vertex_index, 6> v;
          for(int c = 0; c < 3; ++c) {
            v[c] = vid(i + t[c][0], j + t[c][1], k);
            v[c + 3] = vid(i + t[c][0], j + t[c][1], k + 1);
          }
          mesh.add_prism(v, Cell_region::boundary_layer, k + 1);
        }
      }

  for(int k = o.layers; k < nz - 1; ++k)
    for(int j = 0; j < o.cells_y; ++j)
      for(int i = 0; i < o.cells_x; ++i) {
        // six tetrahedra around the diagonal (0,0,0)-(1,1,1): one per order of the axes
        int axes[3] = {0, 1, 2};
        do {
          int c[3] = {0, 0, 0};
          std::array<Vertex_index, 4> v;
          v[0] = vid(i, j, k);
          for(int s = 0; s < 3; ++s) {
            c[axes[s]] = 1;
            v[s + 1] = vid(i + c[0], j + c[1], k + c[2]);
          }
          if(CGAL::orientation(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) !=
             CGAL::POSITIVE)
            std::swap(v[2], v[3]);
          mesh.add_tetrahedron(v[0], v[1], v[2], v[3]);
        } while(std::next_permutation(axes, axes + 3));
      }

  // Boundary faces: the cell faces that no other cell shares, named after the box side they lie on.
  const Patch_id floor = mesh.add_patch("floor"), ceiling = mesh.add_patch("ceiling"),
                 inlet = mesh.add_patch("inlet"), outlet = mesh.add_patch("outlet"),
                 front = mesh.add_patch("front"), back = mesh.add_patch("back");
  std::map<std::array<Vertex_index, 4>, std::pair<int, std::array<Vertex_index, 4>>> faces;
  auto collect = [&](const auto& cells) {
    using Cell = typename std::decay_t<decltype(cells)>::value_type;
    using Faces = Cell_faces<int(std::tuple_size<decltype(Cell::vertices)>::value)>;
    for(const auto& cell : cells)
      for(int f = 0; f < Faces::number_of_faces; ++f) {
        std::array<Vertex_index, 4> oriented{0, 0, 0, Vertex_index(-1)};
        int n = Faces::face[f][3] < 0 ? 3 : 4;
        for(int c = 0; c < n; ++c)
          oriented[c] = cell.vertices[Faces::face[f][c]];
        std::array<Vertex_index, 4> key = oriented;
        std::sort(key.begin(), key.begin() + n);
        auto& entry = faces[key];
        entry.first += 1;
        entry.second = oriented;
      }
  };
  collect(mesh.tetrahedra());
  collect(mesh.prisms());
  for(const auto& [key, entry] : faces) {
    if(entry.first != 1)
      continue;
    const auto& v = entry.second;
    const bool quad = v[3] != Vertex_index(-1);
    const int n = quad ? 4 : 3;
    double cx = 0, cy = 0, cz = 0;
    for(int c = 0; c < n; ++c) {
      cx += CGAL::to_double(mesh.point(v[c]).x()) / n;
      cy += CGAL::to_double(mesh.point(v[c]).y()) / n;
      cz += CGAL::to_double(mesh.point(v[c]).z()) / n;
    }
    // The face lies on one box side: pick the side its centroid is closest to.
    const double d[6] = {cz, o.length_z - cz, cx, o.length_x - cx, cy, o.length_y - cy};
    const Patch_id ids[6] = {floor, ceiling, inlet, outlet, front, back};
    const Patch_id patch = ids[std::min_element(d, d + 6) - d];
    if(quad)
      mesh.add_boundary_quadrilateral(v[0], v[1], v[2], v[3], patch);
    else
      mesh.add_boundary_triangle(v[0], v[1], v[2], patch);
  }
  return mesh;
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_MAKE_LAYERED_BOX_MESH_H
