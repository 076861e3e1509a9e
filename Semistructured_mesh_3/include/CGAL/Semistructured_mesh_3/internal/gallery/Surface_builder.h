// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface_builder: the triangle soup a gallery case is assembled in. Patches
// are built one after the other and share their boundary vertices by index
// (a curve between two patches is sampled once, as a polyline of indices), so
// the assembled surface is conforming by construction, with no merging of
// nearby points afterwards.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SURFACE_BUILDER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SURFACE_BUILDER_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// A polyline of vertex indices of a `Surface_builder`.
using Polyline = std::vector<std::size_t>;

/// The number of equal steps, no longer than `spacing`, that cover `length`.
inline int segments_for(double length, double spacing)
{
  return std::max(1, int(std::ceil(length / spacing - 1e-9)));
}

template <class GeomTraits>
class Surface_builder
{
public:
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;

  explicit Surface_builder(std::string case_name) : case_name_(std::move(case_name)) {}

  const std::string& case_name() const { return case_name_; }

  std::size_t add_point(const Point_3& p)
  {
    points_.push_back(p);
    return points_.size() - 1;
  }
  std::size_t add_point(double x, double y, double z) { return add_point(Point_3(x, y, z)); }

  const Point_3& point(std::size_t i) const { return points_[i]; }
  std::size_t number_of_points() const { return points_.size(); }
  std::size_t number_of_triangles() const { return triangles_.size(); }

  /// The id of patch `name`, added on first use (ids follow first use).
  Patch_id patch(const std::string& name)
  {
    for(std::size_t i = 0; i < patch_names_.size(); ++i)
      if(patch_names_[i] == name)
        return Patch_id(i);
    patch_names_.push_back(name);
    return Patch_id(patch_names_.size() - 1);
  }

  void add_triangle(std::size_t a, std::size_t b, std::size_t c, Patch_id patch)
  {
    if(a == b || b == c || c == a)
      throw Error("gallery case " + case_name_ + ": a triangle of patch " + patch_names_.at(patch) +
                  " repeats a vertex (internal error)");
    triangles_.push_back({a, b, c});
    patches_.push_back(patch);
  }

  /// Adds the quadrilateral `(a,b,c,d)` (counterclockwise seen from outside)
  /// as two triangles split along its shorter diagonal: the better-shaped pair
  /// on a curved surface, and a fixed rule, so the output is deterministic.
  void add_quad(std::size_t a, std::size_t b, std::size_t c, std::size_t d, Patch_id patch)
  {
    if(CGAL::squared_distance(points_[a], points_[c]) <= CGAL::squared_distance(points_[b], points_[d])) {
      add_triangle(a, b, c, patch);
      add_triangle(a, c, d, patch);
    } else {
      add_triangle(a, b, d, patch);
      add_triangle(b, c, d, patch);
    }
  }

  /// The polyline from vertex `a` to vertex `b` in `segments` equal steps;
  /// `a + t (b - a)` keeps a coordinate that `a` and `b` share exactly.
  Polyline add_segment(std::size_t a, std::size_t b, int segments)
  {
    Polyline line{a};
    const Point_3 pa = points_[a];
    const Vector_3 ab = points_[b] - pa;
    for(int i = 1; i < segments; ++i)
      line.push_back(add_point(pa + ab * (double(i) / segments)));
    line.push_back(b);
    return line;
  }

  /// Like `add_segment()`, with as many steps as keep them no longer than `spacing`.
  Polyline add_segment_with_spacing(std::size_t a, std::size_t b, double spacing)
  {
    return add_segment(a, b, segments_for(std::sqrt(CGAL::to_double(CGAL::squared_distance(points_[a], points_[b]))), spacing));
  }

  static int segments_for(double length, double spacing) { return gallery::segments_for(length, spacing); }

  /// Triangles between consecutive rows of a structured grid, `rows[j][i]`.
  /// Rows have the same size, except that a row of one vertex is a pole (fan).
  /// With `closed`, the last column connects back to the first. Triangles are
  /// oriented so that the normal is along (d/di) x (d/dj); `reverse` flips it.
  void add_grid(const std::vector<Polyline>& rows, bool closed, bool reverse, Patch_id patch)
  {
    for(std::size_t j = 0; j + 1 < rows.size(); ++j) {
      const Polyline& lower = rows[j];
      const Polyline& upper = rows[j + 1];
      const std::size_t n = std::max(lower.size(), upper.size());
      const std::size_t columns = closed ? n : n - 1;
      for(std::size_t i = 0; i < columns; ++i) {
        const std::size_t next = (i + 1) % n;
        // At a pole the quad (lower_i, lower_next, upper_next, upper_i) loses a
        // vertex; the triangle left keeps the quad's orientation.
        if(lower.size() == 1) {
          add_oriented_triangle(lower[0], upper[next], upper[i], reverse, patch);
        } else if(upper.size() == 1) {
          add_oriented_triangle(lower[i], lower[next], upper[0], reverse, patch);
        } else if(!reverse) {
          add_quad(lower[i], lower[next], upper[next], upper[i], patch);
        } else {
          add_quad(lower[i], upper[i], upper[next], lower[next], patch);
        }
      }
    }
  }

  /// The assembled surface. Every triangle and patch name made so far is in it;
  /// the caller has made it closed and manifold, which is checked here.
  Tagged_surface_mesh<GeomTraits> build() const
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    if(!PMP::is_polygon_soup_a_polygon_mesh(triangles_))
      throw Error("gallery case " + case_name_ + ": the triangles do not form a manifold surface (internal error" +
                  first_bad_edge() + ")");
    Tagged_surface_mesh<GeomTraits> surface;
    PMP::polygon_soup_to_polygon_mesh(points_, triangles_, surface.mesh());
    surface.patch_names() = patch_names_;
    auto patch_map = surface.patch_map();
    // polygon_soup_to_polygon_mesh adds vertices and faces in soup order into
    // an empty Surface_mesh, so the soup's indices are the mesh's indices;
    // checked, since the patch of each face is set by that index.
    const auto& mesh = surface.mesh();
    if(mesh.number_of_vertices() != points_.size() || mesh.number_of_faces() != triangles_.size())
      throw Error("gallery case " + case_name_ + ": unused points or lost triangles (internal error)");
    std::size_t f = 0;
    for(auto face : faces(mesh)) {
      const auto h = halfedge(face, mesh);
      const std::array<std::size_t, 3> around{std::size_t(source(h, mesh)), std::size_t(target(h, mesh)),
                                              std::size_t(target(next(h, mesh), mesh))};
      const auto& t = triangles_[f];
      const bool same = (around[0] == t[0] && around[1] == t[1] && around[2] == t[2]) ||
                        (around[0] == t[1] && around[1] == t[2] && around[2] == t[0]) ||
                        (around[0] == t[2] && around[1] == t[0] && around[2] == t[1]);
      if(!same)
        throw Error("gallery case " + case_name_ + ": face order changed while building the mesh (internal error)");
      put(patch_map, face, patches_[f]);
      ++f;
    }
    return surface;
  }

private:
  // Where the soup fails to be a closed, consistently oriented surface: an
  // oriented edge used twice, or an edge without its opposite.
  std::string first_bad_edge() const
  {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> uses;
    for(std::size_t t = 0; t < triangles_.size(); ++t)
      for(int k = 0; k < 3; ++k)
        uses[{triangles_[t][k], triangles_[t][(k + 1) % 3]}].push_back(t);
    for(const auto& [edge, users] : uses) {
      const auto opposite = uses.find({edge.second, edge.first});
      const bool lonely = opposite == uses.end();
      if(users.size() > 1 || lonely) {
        std::ostringstream out;
        out << ": edge " << points_[edge.first] << " -> " << points_[edge.second] << " of patch "
            << patch_names_.at(patches_[users.front()]) << (users.size() > 1 ? " is used twice" : " has no opposite");
        if(!lonely)
          out << " (opposite in patch " << patch_names_.at(patches_[opposite->second.front()]) << ")";
        return out.str();
      }
    }
    return "";
  }

  void add_oriented_triangle(std::size_t a, std::size_t b, std::size_t c, bool reverse, Patch_id patch)
  {
    if(!reverse)
      add_triangle(a, b, c, patch);
    else
      add_triangle(a, c, b, patch);
  }

  std::string case_name_;
  std::vector<Point_3> points_;
  std::vector<std::array<std::size_t, 3>> triangles_;
  std::vector<Patch_id> patches_;
  std::vector<std::string> patch_names_;
};

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SURFACE_BUILDER_H
