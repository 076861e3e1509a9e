// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed triangulated fronts made in code, for the tests and the benchmark of
// fill_with_tetrahedra(): boxes, icospheres, a Schoenhardt prism, random
// star-shaped polyhedra, random bumpy tori, and the front left around prism
// layers on a cylinder spanning a channel. Each generator appends its
// points to a Hybrid_mesh_3 and its triangles to a front, oriented outward
// (or inward, for a body inside a far field).

#ifndef SSM3_TEST_FILL_TEST_FRONTS_H
#define SSM3_TEST_FILL_TEST_FRONTS_H

#include <CGAL/Hybrid_mesh_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

namespace fill_test {

using Mesh = CGAL::Hybrid_mesh_3<>;
using Point = Mesh::Point_3;
using Front = std::vector<std::array<CGAL::Semistructured_mesh_3::Vertex_index, 3>>;
using Index = CGAL::Semistructured_mesh_3::Vertex_index;

inline void add_triangle(Front& front, Index a, Index b, Index c, bool outward)
{
  if(outward)
    front.push_back({{a, b, c}});
  else
    front.push_back({{a, c, b}});
}

/// The surface of the box [lo, hi]^3 with n[k] squares along axis k, each square two triangles.
inline void add_box(Mesh& mesh, Front& front, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                    const std::array<int, 3>& n, bool outward = true)
{
  std::map<std::array<int, 3>, Index> index;
  auto vertex = [&](std::array<int, 3> g) {
    const auto it = index.find(g);
    if(it != index.end())
      return it->second;
    double c[3];
    for(int k = 0; k < 3; ++k)
      c[k] = g[k] == n[k] ? hi[k] : lo[k] + (hi[k] - lo[k]) * double(g[k]) / double(n[k]);
    const Index v = mesh.add_vertex(Point(c[0], c[1], c[2]));
    index.emplace(g, v);
    return v;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3; // e_u x e_w = e_axis
      for(int i = 0; i < n[u]; ++i)
        for(int j = 0; j < n[w]; ++j) {
          auto g = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[axis] = side * n[axis];
            p[u] = i + di;
            p[w] = j + dj;
            return vertex(p);
          };
          const Index p00 = g(0, 0), p10 = g(1, 0), p11 = g(1, 1), p01 = g(0, 1);
          const bool out = (side == 1) == outward; // counterclockwise in (u, w) points along +axis
          // Alternate the diagonals so no direction is preferred.
          if((i + j) % 2 == 0) {
            add_triangle(front, p00, p10, p11, out);
            add_triangle(front, p00, p11, p01, out);
          } else {
            add_triangle(front, p00, p10, p01, out);
            add_triangle(front, p10, p11, p01, out);
          }
        }
    }
}

/// An icosphere: the icosahedron subdivided `levels` times, projected on the sphere;
/// vertex radii scaled by `radius_of(unit direction)`.
template <class Radius>
void add_icosphere(Mesh& mesh, Front& front, const Point& centre, int levels, bool outward, Radius radius_of)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                       {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(auto& p : v) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& c : p)
      c /= l;
  }
  for(int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if(it != middle.end())
        return it->second;
      std::array<double, 3> m{};
      for(int k = 0; k < 3; ++k)
        m[std::size_t(k)] = v[std::size_t(a)][std::size_t(k)] + v[std::size_t(b)][std::size_t(k)];
      const double l = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      for(double& c : m)
        c /= l;
      v.push_back(m);
      middle.emplace(key, int(v.size()) - 1);
      return int(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for(const auto& tri : f) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f.swap(next);
  }
  std::vector<Index> id;
  for(const auto& p : v) {
    const double r = radius_of(p);
    id.push_back(mesh.add_vertex(Point(centre.x() + r * p[0], centre.y() + r * p[1], centre.z() + r * p[2])));
  }
  for(const auto& tri : f) // the icosahedron above is listed counterclockwise seen from outside
    add_triangle(front, id[std::size_t(tri[0])], id[std::size_t(tri[1])], id[std::size_t(tri[2])], outward);
}

inline void add_sphere(Mesh& mesh, Front& front, const Point& centre, double radius, int levels, bool outward)
{
  add_icosphere(mesh, front, centre, levels, outward, [radius](const std::array<double, 3>&) { return radius; });
}

/// A uniform double in [0, 1) from a 64-bit Mersenne twister (the same on every platform).
inline double uniform(std::mt19937_64& random) { return double(random() >> 11) * (1.0 / 9007199254740992.0); }

/// A star-shaped polyhedron: icosphere vertices at random radii in [min_radius, 1].
inline void add_random_star_polyhedron(Mesh& mesh, Front& front, std::uint64_t seed, int levels, double min_radius)
{
  std::mt19937_64 random(seed);
  add_icosphere(mesh, front, Point(0, 0, 0), levels, true, [&](const std::array<double, 3>&) {
    return min_radius + (1.0 - min_radius) * uniform(random);
  });
}

/// Schoenhardt's twisted prism: no tetrahedralisation without an interior point.
/// `twist_degrees` in (0, 60); each side quadrilateral is split along its reflex diagonal.
inline void add_schoenhardt_prism(Mesh& mesh, Front& front, double twist_degrees, double height = 1.0)
{
  const double pi = 3.14159265358979323846, twist = twist_degrees * pi / 180.0;
  Index a[3], b[3];
  for(int i = 0; i < 3; ++i) {
    const double angle = 2.0 * pi * i / 3.0;
    a[i] = mesh.add_vertex(Point(std::cos(angle), std::sin(angle), 0.0));
    b[i] = mesh.add_vertex(Point(std::cos(angle + twist), std::sin(angle + twist), height));
  }
  front.push_back({{a[0], a[2], a[1]}});
  front.push_back({{b[0], b[1], b[2]}});
  for(int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    // Quadrilateral (a_i, a_j, b_j, b_i), counterclockwise seen from outside.
    // Diagonal a_i-b_j is reflex iff b_i lies outside the plane of (a_i, a_j, b_j).
    const bool reflex_ab =
      CGAL::orientation(mesh.point(a[i]), mesh.point(a[j]), mesh.point(b[j]), mesh.point(b[i])) == CGAL::POSITIVE;
    if(reflex_ab) {
      front.push_back({{a[i], a[j], b[j]}});
      front.push_back({{a[i], b[j], b[i]}});
    } else {
      front.push_back({{a[i], a[j], b[i]}});
      front.push_back({{a[j], b[j], b[i]}});
    }
  }
}

/// A torus (major radius 1) whose tube radius varies at random in [0.6, 1] * `tube`.
inline void add_random_torus(Mesh& mesh, Front& front, std::uint64_t seed, int around, int across, double tube)
{
  std::mt19937_64 random(seed);
  const double pi = 3.14159265358979323846;
  std::vector<Index> id(std::size_t(around * across));
  for(int i = 0; i < around; ++i)
    for(int j = 0; j < across; ++j) {
      const double theta = 2.0 * pi * i / around, phi = 2.0 * pi * j / across;
      const double r = tube * (0.6 + 0.4 * uniform(random));
      const double rho = 1.0 + r * std::cos(phi);
      id[std::size_t(i * across + j)] = mesh.add_vertex(Point(rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi)));
    }
  auto at = [&](int i, int j) { return id[std::size_t(((i + around) % around) * across + (j + across) % across)]; };
  for(int i = 0; i < around; ++i)
    for(int j = 0; j < across; ++j) {
      // (theta, phi) increasing: d/dtheta x d/dphi points out of the tube.
      front.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
      front.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
    }
}

/// The total thickness of `layers` prism layers, the first `first_layer_height` thick,
/// each `growth_ratio` times the one below.
inline double layer_stack_thickness(double first_layer_height, double growth_ratio, int layers)
{
  return first_layer_height * (std::pow(growth_ratio, layers) - 1.0) / (growth_ratio - 1.0);
}

/// The front left for the tetrahedra around a cylinder (a viscous wall) of `diameter`
/// that spans a channel [-half_width, half_width]^2 x [0, height] from floor to ceiling,
/// once the prism layers on the cylinder (`layer_thickness` in all) are built: the prism
/// tops, a cylinder of radius diameter / 2 + layer_thickness with `around` vertices per
/// ring, and the channel's floor, ceiling and side walls, triangulated to conform to the
/// prism tops' end rings. Floor and ceiling are rings of geometrically growing radius
/// (edges grow from the prism-top size to about half_width * 2 pi / around), blended into
/// the square; every triangle is close to equilateral. One shell, oriented out of the
/// region to fill. `around` must be a multiple of 8 (the square's corners are vertices).
inline void add_layered_cylinder_in_channel(Mesh& mesh, Front& front, double diameter, double layer_thickness,
                                            int around, double half_width, double height)
{
  const double pi = 3.14159265358979323846;
  const double top_radius = 0.5 * diameter + layer_thickness, step = 2.0 * pi / around;
  // Staggered rows half a step apart are near-equilateral at a spacing of sqrt(3)/2 steps.
  const double row_spacing = 0.5 * std::sqrt(3.0) * step;
  const int rows = 2 * (std::max)(1, int(std::lround(height / (row_spacing * top_radius) / 2.0)));
  const int rings = 2 * (std::max)(1, int(std::lround(std::log(half_width / top_radius) / std::log1p(row_spacing) / 2.0)));
  const int wall_rows = (std::max)(1, int(std::lround(height / (1.3 * half_width * step))));
  const double growth = std::pow(half_width / top_radius, 1.0 / rings);

  // Floor and ceiling: ring k, vertex j at angle step * (j + k / 2); the same angles on both.
  auto ring_point = [&](int k, int j, double z) {
    const double theta = step * (j + 0.5 * k), c = std::cos(theta), s = std::sin(theta);
    const double radius = k == rings ? half_width : top_radius * std::pow(growth, k);
    const double blend = std::pow((radius - top_radius) / (half_width - top_radius), 2.0);
    const double to_square = 1.0 / (std::max)(std::abs(c), std::abs(s));
    double x = radius * (c * (1.0 - blend + blend * to_square)), y = radius * (s * (1.0 - blend + blend * to_square));
    if(k == rings) { // exactly on the side walls, and exactly at the corners
      if(std::abs(std::abs(c) - std::abs(s)) < 1e-9)
        x = std::copysign(half_width, c), y = std::copysign(half_width, s);
      else if(std::abs(c) > std::abs(s))
        x = std::copysign(half_width, c);
      else
        y = std::copysign(half_width, s);
    }
    return Point(x, y, z);
  };
  std::vector<std::vector<Index>> floor(std::size_t(rings + 1)), ceiling(std::size_t(rings + 1));
  for(int k = 0; k <= rings; ++k)
    for(int j = 0; j < around; ++j) {
      floor[std::size_t(k)].push_back(mesh.add_vertex(ring_point(k, j, 0.0)));
      ceiling[std::size_t(k)].push_back(mesh.add_vertex(ring_point(k, j, height)));
    }
  auto at = [&](const std::vector<Index>& ring, int j) { return ring[std::size_t((j % around + around) % around)]; };
  for(int k = 0; k < rings; ++k)
    for(int j = 0; j < around; ++j) {
      // a_j, a_j+1 on ring k; b_j on ring k + 1 between them. Counterclockwise seen from
      // above, then outward radially: the normal points down, out of the channel.
      const auto& a = floor[std::size_t(k)];
      const auto& b = floor[std::size_t(k + 1)];
      add_triangle(front, at(a, j), at(a, j + 1), at(b, j), true);
      add_triangle(front, at(b, j), at(a, j + 1), at(b, j + 1), true);
      const auto& c = ceiling[std::size_t(k)];
      const auto& d = ceiling[std::size_t(k + 1)];
      add_triangle(front, at(c, j), at(c, j + 1), at(d, j), false);
      add_triangle(front, at(d, j), at(c, j + 1), at(d, j + 1), false);
    }

  // The prism tops: row m at height * m / rows, vertex j at angle step * (j + m / 2); row 0
  // is the floor's ring 0, row `rows` (an even number of half steps on) the ceiling's.
  std::vector<Index> below = floor[0];
  for(int m = 1; m <= rows; ++m) {
    std::vector<Index> above;
    for(int j = 0; j < around; ++j) {
      if(m == rows)
        above.push_back(at(ceiling[0], j + rows / 2));
      else {
        const double theta = step * (j + 0.5 * m);
        above.push_back(mesh.add_vertex(
          Point(top_radius * std::cos(theta), top_radius * std::sin(theta), height * double(m) / rows)));
      }
    }
    for(int j = 0; j < around; ++j) {
      // The normal points into the cylinder, out of the region.
      add_triangle(front, at(below, j), at(above, j), at(below, j + 1), true);
      add_triangle(front, at(above, j), at(above, j + 1), at(below, j + 1), true);
    }
    below.swap(above);
  }

  // Side walls: `wall_rows` rows above the outer ring. The corners are vertices of it, so
  // no quadrilateral between consecutive columns bends round one.
  const auto& outer = floor[std::size_t(rings)];
  const auto& outer_top = ceiling[std::size_t(rings)];
  std::vector<std::vector<Index>> column(static_cast<std::size_t>(around)); // column[j][n]: above outer vertex j, row n
  for(int j = 0; j < around; ++j) {
    const Point& p = mesh.point(outer[std::size_t(j)]);
    column[std::size_t(j)].push_back(outer[std::size_t(j)]);
    for(int n = 1; n < wall_rows; ++n)
      column[std::size_t(j)].push_back(mesh.add_vertex(Point(p.x(), p.y(), height * double(n) / wall_rows)));
    column[std::size_t(j)].push_back(outer_top[std::size_t(j)]);
  }
  for(int j = 0; j < around; ++j) {
    const auto& here = column[std::size_t(j)];
    const auto& next = column[std::size_t((j + 1) % around)];
    for(std::size_t n = 0; n < std::size_t(wall_rows); ++n) {
      // Counterclockwise seen from above, then up: the normal points out of the channel.
      add_triangle(front, here[n], next[n], next[n + 1], true);
      add_triangle(front, here[n], next[n + 1], here[n + 1], true);
    }
  }
}

} // namespace fill_test

#endif // SSM3_TEST_FILL_TEST_FRONTS_H
