// Simple tagged surfaces made in code for the B-rep and surface meshing
// tests: a box (one patch per side or one patch in all), a box with a
// cubic cavity (external flow around a cube), a closed cylinder, two
// spheres or a pebble in a box (bodies with no B-rep edge on them).
#ifndef SSM3_TEST_BREP_TEST_SHAPES_H
#define SSM3_TEST_BREP_TEST_SHAPES_H

#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace brep_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Surface = CGAL::Semistructured_mesh_3::Tagged_surface_mesh<K>;
using Patch_id = CGAL::Semistructured_mesh_3::Patch_id;

/// Adds the sides of the box [lo, hi] as n x n grids of triangle pairs, with
/// outward normals (or inward if `inward`), patch names prefixed by `prefix`
/// (or all in one patch `single_patch` when not empty).
inline void add_box(Surface& s, const Point& lo, const Point& hi, int n, bool inward, const std::string& prefix,
                    const std::string& single_patch = "")
{
  std::map<std::array<long, 3>, Surface::vertex_descriptor> vertex_at; // grid coordinates -> vertex
  auto vertex = [&](std::array<long, 3> g) {
    auto found = vertex_at.find(g);
    if(found != vertex_at.end())
      return found->second;
    const Point p(lo.x() + (hi.x() - lo.x()) * double(g[0]) / n, lo.y() + (hi.y() - lo.y()) * double(g[1]) / n,
                  lo.z() + (hi.z() - lo.z()) * double(g[2]) / n);
    return vertex_at[g] = s.add_vertex(p);
  };
  // side: fixed axis, fixed value (0 or n), name; the two running axes in right-handed order
  struct Side { int axis; long value; const char* name; };
  const Side sides[6] = {{2, 0, "floor"}, {2, n, "ceiling"}, {1, 0, "front"},
                         {1, n, "back"},  {0, 0, "inlet"},   {0, n, "outlet"}};
  for(const Side& side : sides) {
    const Patch_id patch = s.add_patch(single_patch.empty() ? prefix + side.name : single_patch);
    const int u = (side.axis + 1) % 3, v = (side.axis + 2) % 3;
    // (u, v, axis) is right-handed: quads (i,j)->(i+1,j)->(i+1,j+1) run counterclockwise seen from +axis.
    const bool outward_is_plus = side.value != 0;
    const bool flip = outward_is_plus == inward;
    for(long i = 0; i < n; ++i)
      for(long j = 0; j < n; ++j) {
        std::array<std::array<long, 3>, 4> q;
        const long corners[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
        for(int k = 0; k < 4; ++k) {
          q[k][side.axis] = side.value;
          q[k][u] = corners[k][0];
          q[k][v] = corners[k][1];
        }
        auto a = vertex(q[0]), b = vertex(q[1]), c = vertex(q[2]), d = vertex(q[3]);
        if(flip) {
          s.add_face(a, c, b, patch);
          s.add_face(a, d, c, patch);
        } else {
          s.add_face(a, b, c, patch);
          s.add_face(a, c, d, patch);
        }
      }
  }
}

inline Surface box(int n = 4, const Point& hi = Point(2, 1, 1), const std::string& single_patch = "")
{
  Surface s;
  add_box(s, Point(0, 0, 0), hi, n, false, "", single_patch);
  return s;
}

/// The box [0,4]x[0,2]x[0,2] around a cavity, the cube [1,2]x[0.5,1.5]x[0.5,1.5] (patches "cube_*").
inline Surface box_with_cavity(int n = 4)
{
  Surface s;
  add_box(s, Point(0, 0, 0), Point(4, 2, 2), n, false, "");
  add_box(s, Point(1, 0.5, 0.5), Point(2, 1.5, 1.5), n, true, "cube_");
  return s;
}

/// Closed cylinder of radius r along z from 0 to height: patches side, bottom, top.
inline Surface cylinder(int segments = 48, int layers = 6, double r = 1, double height = 2)
{
  Surface s;
  const Patch_id side = s.add_patch("side"), bottom = s.add_patch("bottom"), top = s.add_patch("top");
  std::vector<std::vector<Surface::vertex_descriptor>> ring(layers + 1);
  for(int j = 0; j <= layers; ++j)
    for(int i = 0; i < segments; ++i) {
      const double a = 2 * CGAL_PI * i / segments;
      ring[j].push_back(s.add_vertex(Point(r * std::cos(a), r * std::sin(a), height * j / layers)));
    }
  for(int j = 0; j < layers; ++j)
    for(int i = 0; i < segments; ++i) {
      const int k = (i + 1) % segments;
      s.add_face(ring[j][i], ring[j][k], ring[j + 1][k], side);
      s.add_face(ring[j][i], ring[j + 1][k], ring[j + 1][i], side);
    }
  const auto c0 = s.add_vertex(Point(0, 0, 0)), c1 = s.add_vertex(Point(0, 0, height));
  for(int i = 0; i < segments; ++i) {
    const int k = (i + 1) % segments;
    s.add_face(c0, ring[0][k], ring[0][i], bottom);
    s.add_face(c1, ring[layers][i], ring[layers][k], top);
  }
  return s;
}

/// Adds a sphere of radius r around `centre` in patch `name`: an icosahedron
/// whose faces are split in four `subdivisions` times, the new points pushed
/// onto the sphere. Normals point inward (into the body: out of the flow).
inline void add_icosphere(Surface& s, const Point& centre, double r, int subdivisions, const std::string& name)
{
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> points{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> faces{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  const auto unit = [](std::array<double, 3> p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{{p[0] / l, p[1] / l, p[2] / l}};
  };
  for(auto& p : points)
    p = unit(p);
  for(int round = 0; round < subdivisions; ++round) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    const auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      const auto found = middle.find(key);
      if(found != middle.end())
        return found->second;
      points.push_back(unit({{points[a][0] + points[b][0], points[a][1] + points[b][1], points[a][2] + points[b][2]}}));
      return middle[key] = points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    for(const auto& [a, b, c] : faces) {
      const std::size_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    faces = finer;
  }
  const Patch_id patch = s.add_patch(name);
  std::vector<Surface::vertex_descriptor> vertices;
  for(const auto& p : points)
    vertices.push_back(s.add_vertex(Point(centre.x() + r * p[0], centre.y() + r * p[1], centre.z() + r * p[2])));
  for(const auto& [a, b, c] : faces)
    s.add_face(vertices[a], vertices[c], vertices[b], patch); // inward
}

/// Two spheres of radius r, `gap` apart along x on either side of `centre`
/// (patches sphere1 and sphere2: bodies with no B-rep edge on them), in the
/// box [-2, 2] x [-1.2, 1.2]^2 (the six patches of `add_box`, n x n grids).
inline Surface two_spheres_in_box(double gap, double r = 0.2, const Point& centre = Point(0, 0.6, 0.6),
                                  int subdivisions = 3, int n = 4)
{
  Surface s;
  add_box(s, Point(-2, -1.2, -1.2), Point(2, 1.2, 1.2), n, false, "");
  add_icosphere(s, Point(centre.x() - r - gap / 2, centre.y(), centre.z()), r, subdivisions, "sphere1");
  add_icosphere(s, Point(centre.x() + r + gap / 2, centre.y(), centre.z()), r, subdivisions, "sphere2");
  return s;
}

/// A pebble (a sphere of radius 0.05, patch pebble) 0.05 from the floor and
/// from the front of the box of `two_spheres_in_box()`: at the box's size
/// 0.4 it cannot be resolved (Mesh_3 runs out of its budget there, and
/// remeshing shrinks the pebble to a third of its area).
inline Surface pebble_in_box()
{
  Surface s;
  add_box(s, Point(-2, -1.2, -1.2), Point(2, 1.2, 1.2), 4, false, "");
  add_icosphere(s, Point(0.1, -1.1, -1.1), 0.05, 3, "pebble");
  return s;
}

} // namespace brep_test

#endif
