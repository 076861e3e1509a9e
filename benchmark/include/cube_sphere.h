// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The wall surface the layer benchmarks inflate: a sphere of any size made
// from a cube's grid, one patch "wall".
#ifndef SSM3_BENCHMARK_CUBE_SPHERE_H
#define SSM3_BENCHMARK_CUBE_SPHERE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

#include <array>
#include <cmath>
#include <map>

namespace ssm3_benchmark {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

/// A cube of s x s squares per side (two triangles each), projected on the
/// unit sphere; faces oriented toward the centre (out of the fluid outside).
inline CGAL::Semistructured_mesh_3::Tagged_surface_mesh<K> cube_sphere(int s)
{
  CGAL::Semistructured_mesh_3::Tagged_surface_mesh<K> surface;
  const auto patch = surface.add_patch("wall");
  std::map<std::array<int, 3>, CGAL::Semistructured_mesh_3::Tagged_surface_mesh<K>::vertex_descriptor> vertices;
  const auto vertex = [&](std::array<int, 3> g) {
    const auto found = vertices.find(g);
    if(found != vertices.end())
      return found->second;
    // equal-angle grid on each side for more uniform triangles
    double c[3];
    for(int k = 0; k < 3; ++k)
      c[k] = std::tan((2.0 * g[std::size_t(k)] / s - 1) * CGAL_PI / 4);
    const double l = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const auto v = surface.add_vertex(K::Point_3(c[0] / l, c[1] / l, c[2] / l));
    vertices.emplace(g, v);
    return v;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side)
      for(int i = 0; i < s; ++i)
        for(int j = 0; j < s; ++j) {
          const auto at = [&](int a, int b) {
            std::array<int, 3> g;
            g[std::size_t(axis)] = side * s;
            g[std::size_t((axis + 1) % 3)] = a;
            g[std::size_t((axis + 2) % 3)] = b;
            return vertex(g);
          };
          auto p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          // (u, v, axis) is right-handed: counterclockwise seen from outside on the + side; reversed here
          if(side == 1) {
            surface.add_face(p00, p11, p10, patch);
            surface.add_face(p00, p01, p11, patch);
          } else {
            surface.add_face(p00, p10, p11, patch);
            surface.add_face(p00, p11, p01, patch);
          }
        }
  return surface;
}

} // namespace ssm3_benchmark

#endif // SSM3_BENCHMARK_CUBE_SPHERE_H
