// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Hybrid_mesh_3: the volume mesh every stage of the package produces: points,
// tetrahedra, pyramids and prisms, and the boundary triangles and
// quadrilaterals, each tagged with the patch it lies on.

#ifndef CGAL_HYBRID_MESH_3_H
#define CGAL_HYBRID_MESH_3_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Semistructured_mesh_3/Error.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// Index of a vertex in a `Hybrid_mesh_3`.
using Vertex_index = std::uint32_t;

/// Index of a boundary patch in a `Hybrid_mesh_3` (position in `patch_names()`).
using Patch_id = std::int32_t;

namespace internal {

/// The position of `name` in `names`, or -1.
inline Patch_id find_patch_name(const std::vector<std::string>& names, const std::string& name)
{
  for(std::size_t i = 0; i < names.size(); ++i)
    if(names[i] == name)
      return Patch_id(i);
  return -1;
}

/// The position of `name` in `names`, appended if it is not there.
inline Patch_id add_patch_name(std::vector<std::string>& names, const std::string& name)
{
  const Patch_id found = find_patch_name(names, name);
  if(found >= 0)
    return found;
  names.push_back(name);
  return Patch_id(names.size() - 1);
}

} // namespace internal

/// The three kinds of volume cells.
enum class Cell_type : std::uint8_t { tetrahedron, pyramid, prism };

/// Where a cell comes from.
enum class Cell_region : std::uint8_t {
  boundary_layer, ///< a prism (or split tet) of the inflated layers; `layer` is 1 at the wall
  transition,     ///< a pyramid or tet made where layers were removed or collapsed
  interior        ///< a tetrahedron of the interior fill
};

inline const char* to_string(Cell_type t)
{
  switch(t) {
  case Cell_type::tetrahedron: return "tetrahedron";
  case Cell_type::pyramid: return "pyramid";
  default: return "prism";
  }
}

inline const char* to_string(Cell_region r)
{
  switch(r) {
  case Cell_region::boundary_layer: return "boundary_layer";
  case Cell_region::transition: return "transition";
  default: return "interior";
  }
}

/// A cell with `N` vertices: 4 tetrahedron, 5 pyramid, 6 prism.
template <int N>
struct Cell
{
  std::array<Vertex_index, N> vertices;
  Cell_region region = Cell_region::interior;
  /// Layer index for boundary-layer cells (1 = at the wall), 0 otherwise.
  int layer = 0;

  friend bool operator==(const Cell& a, const Cell& b)
  {
    return a.vertices == b.vertices && a.region == b.region && a.layer == b.layer;
  }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

/// A boundary face with `N` vertices (3 or 4), oriented with its normal
/// (right-hand rule) pointing out of the meshed domain.
template <int N>
struct Boundary_face
{
  std::array<Vertex_index, N> vertices;
  Patch_id patch = 0;

  friend bool operator==(const Boundary_face& a, const Boundary_face& b)
  {
    return a.vertices == b.vertices && a.patch == b.patch;
  }
  friend bool operator!=(const Boundary_face& a, const Boundary_face& b) { return !(a == b); }
};

/// Local faces of each cell type, each listed so that its normal (right-hand
/// rule) points out of the cell. A triangle is padded with -1.
template <int N> struct Cell_faces;

template <> struct Cell_faces<4>
{
  static constexpr int number_of_faces = 4;
  static constexpr int face[4][4] = {{0, 2, 1, -1}, {0, 1, 3, -1}, {1, 2, 3, -1}, {0, 3, 2, -1}};
};

template <> struct Cell_faces<5>
{
  static constexpr int number_of_faces = 5;
  static constexpr int face[5][4] = {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
};

template <> struct Cell_faces<6>
{
  static constexpr int number_of_faces = 5;
  static constexpr int face[5][4] = {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
};

} // namespace Semistructured_mesh_3

/// \ingroup PkgSemistructuredMesh3Ref
///
/// A hybrid volume mesh: tetrahedra, pyramids and prisms sharing one array of
/// points, plus the boundary faces, each tagged with a named patch.
///
/// Vertex order: Gmsh's linear cells, so the Gmsh writer and reader copy it
/// unchanged. VTK's tetrahedron and pyramid are the same; VTK's wedge lists
/// its bottom triangle the other way round (clockwise seen from the top, as do
/// SU2 and Medit), so those writers, and only they, write a prism as
/// `(0,2,1,3,5,4)`, in one place each (tests read the files back with outside
/// tools and check every volume is positive, which catches a wrong order):
/// - tetrahedron `(0,1,2,3)`: vertex 3 on the positive side of the triangle
///   `(0,1,2)`, i.e. `CGAL::orientation(p0,p1,p2,p3) == POSITIVE`;
/// - pyramid `(0,1,2,3,4)`: base quadrilateral `(0,1,2,3)` counterclockwise
///   seen from the apex 4;
/// - prism `(0,1,2,3,4,5)`: bottom triangle `(0,1,2)` counterclockwise seen
///   from the top triangle `(3,4,5)`; vertex `i+3` lies above vertex `i`
///   (for a boundary-layer prism, the bottom is on the wall side).
///
/// Boundary faces are oriented with their normal pointing out of the domain.
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Hybrid_mesh_3
{
public:
  using Geom_traits = GeomTraits;
  using FT = typename GeomTraits::FT;
  using Point_3 = typename GeomTraits::Point_3;
  using Vertex_index = Semistructured_mesh_3::Vertex_index;
  using Patch_id = Semistructured_mesh_3::Patch_id;
  using Cell_region = Semistructured_mesh_3::Cell_region;
  using Cell_type = Semistructured_mesh_3::Cell_type;
  using Tetrahedron = Semistructured_mesh_3::Cell<4>;
  using Pyramid = Semistructured_mesh_3::Cell<5>;
  using Prism = Semistructured_mesh_3::Cell<6>;
  using Boundary_triangle = Semistructured_mesh_3::Boundary_face<3>;
  using Boundary_quadrilateral = Semistructured_mesh_3::Boundary_face<4>;

  // ---- building ----------------------------------------------------------

  Vertex_index add_vertex(const Point_3& p)
  {
    points_.push_back(p);
    return Vertex_index(points_.size() - 1);
  }

  std::size_t add_tetrahedron(Vertex_index a, Vertex_index b, Vertex_index c, Vertex_index d,
                              Cell_region region = Cell_region::interior, int layer = 0)
  {
    tetrahedra_.push_back(Tetrahedron{{a, b, c, d}, region, layer});
    return tetrahedra_.size() - 1;
  }

  std::size_t add_pyramid(Vertex_index a, Vertex_index b, Vertex_index c, Vertex_index d, Vertex_index apex,
                          Cell_region region = Cell_region::transition, int layer = 0)
  {
    pyramids_.push_back(Pyramid{{a, b, c, d, apex}, region, layer});
    return pyramids_.size() - 1;
  }

  std::size_t add_prism(const std::array<Vertex_index, 6>& v, Cell_region region = Cell_region::boundary_layer,
                        int layer = 1)
  {
    prisms_.push_back(Prism{v, region, layer});
    return prisms_.size() - 1;
  }

  std::size_t add_boundary_triangle(Vertex_index a, Vertex_index b, Vertex_index c, Patch_id patch)
  {
    boundary_triangles_.push_back(Boundary_triangle{{a, b, c}, patch});
    return boundary_triangles_.size() - 1;
  }

  std::size_t add_boundary_quadrilateral(Vertex_index a, Vertex_index b, Vertex_index c, Vertex_index d,
                                         Patch_id patch)
  {
    boundary_quadrilaterals_.push_back(Boundary_quadrilateral{{a, b, c, d}, patch});
    return boundary_quadrilaterals_.size() - 1;
  }

  /// Adds a patch named `name` and returns its id; an existing name returns the existing id.
  Patch_id add_patch(const std::string& name)
  {
    return Semistructured_mesh_3::internal::add_patch_name(patch_names_, name);
  }

  /// The id of the patch named `name`, or -1.
  Patch_id find_patch(const std::string& name) const
  {
    return Semistructured_mesh_3::internal::find_patch_name(patch_names_, name);
  }

  const std::string& patch_name(Patch_id id) const
  {
    if(id < 0 || std::size_t(id) >= patch_names_.size())
      throw Semistructured_mesh_3::Input_error("Hybrid_mesh_3: no patch with id " + std::to_string(id));
    return patch_names_[std::size_t(id)];
  }

  void reserve(std::size_t vertices, std::size_t tetrahedra, std::size_t pyramids = 0, std::size_t prisms = 0)
  {
    points_.reserve(vertices);
    tetrahedra_.reserve(tetrahedra);
    pyramids_.reserve(pyramids);
    prisms_.reserve(prisms);
  }

  void clear() { *this = Hybrid_mesh_3(); }

  // ---- access ------------------------------------------------------------

  const Point_3& point(Vertex_index v) const { return points_[v]; }
  Point_3& point(Vertex_index v) { return points_[v]; }

  const std::vector<Point_3>& points() const { return points_; }
  std::vector<Point_3>& points() { return points_; }
  const std::vector<Tetrahedron>& tetrahedra() const { return tetrahedra_; }
  std::vector<Tetrahedron>& tetrahedra() { return tetrahedra_; }
  const std::vector<Pyramid>& pyramids() const { return pyramids_; }
  std::vector<Pyramid>& pyramids() { return pyramids_; }
  const std::vector<Prism>& prisms() const { return prisms_; }
  std::vector<Prism>& prisms() { return prisms_; }
  const std::vector<Boundary_triangle>& boundary_triangles() const { return boundary_triangles_; }
  std::vector<Boundary_triangle>& boundary_triangles() { return boundary_triangles_; }
  const std::vector<Boundary_quadrilateral>& boundary_quadrilaterals() const { return boundary_quadrilaterals_; }
  std::vector<Boundary_quadrilateral>& boundary_quadrilaterals() { return boundary_quadrilaterals_; }
  const std::vector<std::string>& patch_names() const { return patch_names_; }
  std::vector<std::string>& patch_names() { return patch_names_; }

  /// Cells of `N` vertices: `cells<4>()` are the tetrahedra, `cells<5>()` the
  /// pyramids, `cells<6>()` the prisms (for code generic over the cell type).
  template <int N>
  const std::vector<Semistructured_mesh_3::Cell<N>>& cells() const
  {
    if constexpr(N == 4)
      return tetrahedra_;
    else if constexpr(N == 5)
      return pyramids_;
    else
      return prisms_;
  }

  template <int N>
  const std::vector<Semistructured_mesh_3::Boundary_face<N>>& boundary_faces() const
  {
    if constexpr(N == 3)
      return boundary_triangles_;
    else
      return boundary_quadrilaterals_;
  }

  std::size_t number_of_vertices() const { return points_.size(); }
  std::size_t number_of_cells() const { return tetrahedra_.size() + pyramids_.size() + prisms_.size(); }
  std::size_t number_of_boundary_faces() const
  {
    return boundary_triangles_.size() + boundary_quadrilaterals_.size();
  }
  std::size_t number_of_patches() const { return patch_names_.size(); }

private:
  std::vector<Point_3> points_;
  std::vector<Tetrahedron> tetrahedra_;
  std::vector<Pyramid> pyramids_;
  std::vector<Prism> prisms_;
  std::vector<Boundary_triangle> boundary_triangles_;
  std::vector<Boundary_quadrilateral> boundary_quadrilaterals_;
  std::vector<std::string> patch_names_;
};

} // namespace CGAL

#endif // CGAL_HYBRID_MESH_3_H
