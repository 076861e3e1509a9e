// Simple tagged surfaces made in code for the B-rep and surface meshing
// tests: a box (one patch per side or one patch in all), a box with a
// cubic cavity (external flow around a cube), a closed cylinder.
#ifndef SSM3_TEST_BREP_TEST_SHAPES_H
#define SSM3_TEST_BREP_TEST_SHAPES_H

#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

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

} // namespace brep_test

#endif
