// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The overlap checks, two exact tests on candidate pairs from
// CGAL::box_intersection_d (never all pairs):
//
// 1. Two cells that share no vertex must not meet at all: in a valid mesh two
//    cells meet only in a face, edge or vertex they share, so for
//    vertex-disjoint cells any contact, even touching, is a defect. Where
//    the other checks pass this test cannot fail (the degree argument of
//    check_mesh.h), so check_mesh() runs it only to name the cells of a mesh
//    already found faulty, or when asked to.
// 2. No cell may meet a boundary face, other than the cell the face lies on,
//    anywhere but in the vertices, edge or face they share. A cell reaching
//    across a boundary face covers space beyond the boundary: with the face
//    checks this is exactly what is needed for the cells to cover the domain
//    once (see check_mesh.h), and it also catches overlapping cells that
//    share a vertex, which test 1 cannot see.
//
// Each pair is decided exactly, cheapest argument first:
//  - the certified floating-point separation filter (Certified_separation.h)
//    along the face normals of both elements, for elements sharing no vertex;
//  - for a face and a cell sharing vertices: the face's plane, with the cell
//    on one closed side; then the cell meets that plane only in its vertices
//    on it, which the legal-contact predicate (Simplex_contact.h) compares
//    with the face;
//  - otherwise exact predicates on the tetrahedra of the cell's positive
//    split: CGAL's do_intersect for two cells, the legal-contact predicate
//    for a face against each tetrahedron.
// Inverted cells, and cells that cannot be read, are already defects and are
// left out.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_OVERLAP_CHECK_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_OVERLAP_CHECK_H

#include <CGAL/box_intersection_d.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif
#include <CGAL/Intersections_3/Point_3_Triangle_3.h>
#include <CGAL/Intersections_3/Tetrahedron_3_Tetrahedron_3.h>
#include <CGAL/Semistructured_mesh_3/internal/Buffer_allocator.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Cell_splits.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Certified_separation.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Dynamic_box_octree.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Boundary_face_parts.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Cell_validity.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Face_conformity.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Simplex_contact.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class Mesh>
class Overlap_checker
{
  using GT = typename Mesh::Geom_traits;
  using Point = typename GT::Point_3;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
  using Contact = Simplex_contact<GT>;

public:
  Overlap_checker(const Mesh& mesh, const Element_status& status, const Cell_validity_table& validity,
                  const Face_adjacency& adjacency)
    : mesh_(mesh), status_(status), validity_(validity), adjacency_(adjacency), numbering_(mesh)
  {
  }

  /// Test 2: no cell meets a foreign boundary face.
  void check_cells_against_boundary_faces(Defect_collector& defects)
  {
    make_cell_boxes();
    check_boundary_faces_against_cells(defects);
  }

  /// Test 1: vertex-disjoint cells do not meet.
  void check_vertex_disjoint_cells(Defect_collector& defects)
  {
    make_cell_boxes();
    std::vector<Box> boxes; // box_intersection_d reorders them: only their set matters
    boxes.reserve(cells_.size());
    for(std::size_t i = 0; i < cells_.size(); ++i)
      boxes.emplace_back(Bbox_3(boxes_[i].min[0], boxes_[i].min[1], boxes_[i].min[2], boxes_[i].max[0],
                                boxes_[i].max[1], boxes_[i].max[2]),
                         cells_[i]);
    check_cell_pairs(boxes, defects);
  }

private:
  // cells_: the cells with a positive split whose points can be read, in order; boxes_: their boxes.
  // Made on all cores in fixed chunks of cell numbers, each chunk's cells after those of the chunks before.
  void make_cell_boxes()
  {
    if(boxes_made_)
      return;
    boxes_made_ = true;
    compact_in_order(
      numbering_.number_of_cells(),
      [&](std::size_t id) { return status_.cell_measurable(id) && validity_.positive_split[id] >= 0; },
      [&](std::size_t m) {
        cells_.resize(m);
        boxes_.resize(m);
      },
      [&](std::size_t id, std::size_t k) {
        const Cell_vertices v = cell_vertices(mesh_, numbering_, id);
        Bbox_3 bbox = mesh_.point(v[0]).bbox(); // contains the point whatever the kernel's number type
        for(int j = 1; j < v.size; ++j)
          bbox += mesh_.point(v[j]).bbox();
        for(int i = 0; i < 3; ++i) {
          boxes_[k].min[std::size_t(i)] = bbox.min(i);
          boxes_[k].max[std::size_t(i)] = bbox.max(i);
        }
        cells_[k] = std::uint32_t(id);
      });
  }

  void check_cell_pairs(std::vector<Box>& cell_boxes, Defect_collector& defects)
  {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> overlaps;
    CGAL::box_self_intersection_d(cell_boxes.begin(), cell_boxes.end(), [&](const Box& a, const Box& b) {
      if(cells_overlap(a.info(), b.info()))
        overlaps.emplace_back((std::min)(a.info(), b.info()), (std::max)(a.info(), b.info()));
    });
    std::sort(overlaps.begin(), overlaps.end());
    for(const auto& [a, b] : overlaps)
      defects.add(Defect_kind::overlapping_cells, [&, a = a, b = b] {
        return describe_cell(mesh_, numbering_.type(a), numbering_.index(a)) + " and " +
               describe_cell(mesh_, numbering_.type(b), numbering_.index(b)) + " intersect but share no vertex";
      });
  }

  // A boundary triangle, or half of a boundary quadrilateral cut along 0-2.
  struct Face_part
  {
    std::array<Vertex_index, 3> vertices;
    std::uint32_t face;
    std::uint8_t size;      // 3 or 4: which boundary face list
    std::uint32_t own_cell; // the cell the face lies on, or no_cell
  };
  static constexpr std::uint32_t no_cell = std::uint32_t(-1);

  // The indices of `boxes` in the Morton order of their centres (21 bits per axis over the boxes' extent;
  // ties by index): neighbours in space end up near each other.
  template <class Boxes>
  static std::vector<std::uint32_t> morton_order(const Boxes& boxes)
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(boxes.size());
    if(boxes.empty())
      return {};
    Box_3 all = boxes[0];
    for(const Box_3& b : boxes)
      all.extend(b);
    const auto spread = [](std::uint64_t x) { // the 21 low bits of x, two zero bits between each
      x &= 0x1fffff;
      x = (x | x << 32) & 0x1f00000000ffffULL;
      x = (x | x << 16) & 0x1f0000ff0000ffULL;
      x = (x | x << 8) & 0x100f00f00f00f00fULL;
      x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
      x = (x | x << 2) & 0x1249249249249249ULL;
      return x;
    };
    for_each_index(0, boxes.size(), [&](std::size_t i) {
      std::uint64_t key = 0;
      for(std::size_t k = 0; k < 3; ++k) {
        const double extent = all.max[k] - all.min[k];
        const double t = extent > 0 ? (0.5 * (boxes[i].min[k] + boxes[i].max[k]) - all.min[k]) / extent : 0;
        key |= spread(std::uint64_t((std::min)(1.0, (std::max)(0.0, t)) * 2097151.0)) << k;
      }
      keyed[i] = {key, std::uint32_t(i)};
    }, true);
    sort_in_parallel(keyed.begin(), keyed.end(), true);
    std::vector<std::uint32_t> order(boxes.size());
    for(std::size_t i = 0; i < keyed.size(); ++i)
      order[i] = keyed[i].second;
    return order;
  }

  void check_boundary_faces_against_cells(Defect_collector& defects)
  {
    std::vector<std::uint32_t> own_cell[2];
    own_cell[0].assign(mesh_.boundary_triangles().size(), no_cell);
    own_cell[1].assign(mesh_.boundary_quadrilaterals().size(), no_cell);
    for(const Boundary_face_on_cell& link : adjacency_.boundary)
      own_cell[link.number_of_vertices - 3][link.boundary_face] = link.cell;

    std::vector<Face_part> parts;
    for(const Boundary_face_part& p : boundary_face_parts(mesh_, status_, gt_))
      parts.push_back(Face_part{p.vertices, p.face, p.size, own_cell[p.size - 3][p.face]});
    // The face parts in a loose octree; each cell asks it for the parts whose
    // boxes meet its own, the cells on all cores where TBB is. Each pair's
    // verdict is its own and the crossings are sorted below, so the report
    // does not depend on the number of threads.
    Dynamic_box_octree index;
    std::vector<Box_3> part_boxes(parts.size());
    if(!parts.empty()) {
      Box_3 domain;
      for(std::size_t i = 0; i < parts.size(); ++i) {
        const auto& v = parts[i].vertices;
        part_boxes[i] = Box_3::around<Point>({&mesh_.point(v[0]), &mesh_.point(v[1]), &mesh_.point(v[2])});
        if(i == 0)
          domain = part_boxes[i];
        else
          domain.extend(part_boxes[i]);
      }
      index.reset(domain);
      for(std::size_t i = 0; i < parts.size(); ++i)
        index.insert(Dynamic_box_octree::Id(i), part_boxes[i]);
    }
    // The cells in groups of neighbours (consecutive in the Morton order of their boxes' centres), one
    // query of the octree per group with the box around it; each cell is then tested against the parts
    // found whose boxes meet its own: the pairs of one query per cell, an eighth of the queries.
    const Buffer<Box_3>& boxes = boxes_;
    const std::vector<std::uint32_t> order = morton_order(boxes);
    constexpr std::size_t group = 8;
    const std::size_t number_of_groups = (order.size() + group - 1) / group;
    // (cell, boundary face size, boundary face index), each listed once
    using Crossing = std::tuple<std::uint32_t, int, std::uint32_t>;
    std::vector<Crossing> crossings;
    const auto test_group = [&](std::size_t g, std::vector<Crossing>& out) {
      const std::size_t begin = g * group, end = (std::min)(order.size(), begin + group);
      Box_3 around = boxes[order[begin]];
      for(std::size_t k = begin + 1; k < end; ++k)
        around.extend(boxes[order[k]]);
      static thread_local std::vector<Dynamic_box_octree::Id> near;
      near.clear();
      index.for_each_overlapping(around, [&](Dynamic_box_octree::Id id) { near.push_back(id); });
      for(std::size_t k = begin; k < end; ++k) {
        const Box_3& box = boxes[order[k]];
        const std::uint32_t cell = cells_[order[k]];
        for(Dynamic_box_octree::Id id : near) {
          const Face_part& part = parts[id];
          if(cell != part.own_cell && part_boxes[id].overlaps(box) && face_part_meets_cell(part, cell))
            out.emplace_back(cell, int(part.size), part.face);
        }
      }
    };
#ifdef CGAL_LINKED_WITH_TBB
    tbb::enumerable_thread_specific<std::vector<Crossing>> found;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, number_of_groups, 32),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t g = r.begin(); g != r.end(); ++g)
                          test_group(g, found.local());
                      });
    for(const auto& f : found)
      crossings.insert(crossings.end(), f.begin(), f.end());
#else
    for(std::size_t g = 0; g < number_of_groups; ++g)
      test_group(g, crossings);
#endif
    std::sort(crossings.begin(), crossings.end());
    crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
    for(const auto& [cell, size, face] : crossings)
      defects.add(Defect_kind::overlapping_cells, [&, cell = cell, size = size, face = face] {
        const std::uint32_t own = own_cell[size - 3][face];
        return describe_cell(mesh_, numbering_.type(cell), numbering_.index(cell)) + " meets " +
               describe_boundary_face(mesh_, size, face) +
               (own == no_cell ? std::string(" (a face on no cell)")
                               : " of " + describe_cell(mesh_, numbering_.type(own), numbering_.index(own))) +
               " other than where they share vertices: it reaches across or touches the boundary";
      });
  }

  static bool is_vertex_of(const Cell_vertices& c, Vertex_index v)
  {
    for(int k = 0; k < c.size; ++k)
      if(c[k] == v)
        return true;
    return false;
  }

  // Calls f(Cell_faces<N>()) for the type of a cell of `number_of_vertices` vertices.
  template <class F>
  static void with_faces(int number_of_vertices, F&& f)
  {
    if(number_of_vertices == 4)
      f(Cell_faces<4>());
    else if(number_of_vertices == 5)
      f(Cell_faces<5>());
    else
      f(Cell_faces<6>());
  }

  // The points of a cell, and its face normals (doubles: directions for the filter).
  struct Cell_geometry
  {
    int number_of_points = 0, number_of_normals = 0;
    std::array<Vector_3d, 6> points;
    std::array<Vector_3d, 5> normals;
  };

  Cell_geometry geometry(const Cell_vertices& c) const
  {
    Cell_geometry g;
    g.number_of_points = c.size;
    for(int k = 0; k < c.size; ++k)
      g.points[k] = Vector_3d::from_point(mesh_.point(c[k]));
    with_faces(c.size, [&](auto faces_tag) {
      using Faces = decltype(faces_tag);
      for(int f = 0; f < Faces::number_of_faces; ++f) {
        const int* v = Faces::face[f];
        const Vector_3d& a = g.points[v[0]];
        const Vector_3d& b = g.points[v[1]];
        const Vector_3d& d = g.points[v[2]];
        g.normals[g.number_of_normals++] =
          v[3] < 0 ? (b - a).cross(d - a) : (d - a).cross(g.points[v[3]] - b); // a quadrilateral: its diagonals
      }
    });
    return g;
  }

  // Is one of the two certainly beyond the plane of a face of the other?
  static bool certainly_separated(const Cell_geometry& a, const Cell_geometry& b)
  {
    for(int k = 0; k < a.number_of_normals; ++k)
      if(certainly_beyond_along(a.normals[k], a.points.data(), a.number_of_points, b.points.data(),
                                b.number_of_points))
        return true;
    for(int k = 0; k < b.number_of_normals; ++k)
      if(certainly_beyond_along(b.normals[k], b.points.data(), b.number_of_points, a.points.data(),
                                a.number_of_points))
        return true;
    return false;
  }

  // The edges of a cell of `n` vertices, as pairs of local vertices.
  static int cell_edges(int n, std::array<std::array<int, 2>, 9>& edges)
  {
    static const std::array<std::array<int, 2>, 9> tetrahedron{{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
    static const std::array<std::array<int, 2>, 9> pyramid{
      {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}};
    static const std::array<std::array<int, 2>, 9> prism{
      {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}}};
    edges = n == 4 ? tetrahedron : (n == 5 ? pyramid : prism);
    return n == 4 ? 6 : (n == 5 ? 8 : 9);
  }

  // The separating axis theorem's other candidates: an edge of each.
  static bool certainly_separated_by_edge_pairs(const Cell_geometry& a, const Cell_geometry& b)
  {
    std::array<std::array<int, 2>, 9> edges_a, edges_b;
    const int na = cell_edges(a.number_of_points, edges_a), nb = cell_edges(b.number_of_points, edges_b);
    for(int i = 0; i < na; ++i) {
      const Vector_3d ea = a.points[edges_a[i][1]] - a.points[edges_a[i][0]];
      for(int j = 0; j < nb; ++j) {
        const Vector_3d n = ea.cross(b.points[edges_b[j][1]] - b.points[edges_b[j][0]]);
        if(certainly_separated_along(n, a.points.data(), a.number_of_points, b.points.data(), b.number_of_points))
          return true;
      }
    }
    return false;
  }

  template <int N>
  void split_tetrahedra(const Cell_vertices& c, int split, std::vector<std::array<Vertex_index, 4>>& out) const
  {
    using Splits = Cell_splits<N>;
    for(int k = 0; k < Splits::tetrahedra_per_split; ++k) {
      const int* t = Splits::tetrahedron[Splits::split[split][k]];
      out.push_back({{c[t[0]], c[t[1]], c[t[2]], c[t[3]]}});
    }
  }

  // The tetrahedra (as vertex indices) of the positive split of cell `id`.
  void tetrahedra_of(std::size_t id, const Cell_vertices& c, std::vector<std::array<Vertex_index, 4>>& out) const
  {
    out.clear();
    const int split = validity_.positive_split[id];
    if(c.size == 4)
      split_tetrahedra<4>(c, split, out);
    else if(c.size == 5)
      split_tetrahedra<5>(c, split, out);
    else
      split_tetrahedra<6>(c, split, out);
  }

  typename GT::Tetrahedron_3 tetrahedron(const std::array<Vertex_index, 4>& t) const
  {
    return gt_.construct_tetrahedron_3_object()(mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2]),
                                                mesh_.point(t[3]));
  }

  bool cells_overlap(std::size_t a_id, std::size_t b_id)
  {
    const Cell_vertices a = cell_vertices(mesh_, numbering_, a_id);
    const Cell_vertices b = cell_vertices(mesh_, numbering_, b_id);
    for(int i = 0; i < a.size; ++i)
      if(is_vertex_of(b, a[i]))
        return false; // neighbours: their contact is the business of the face checks and of test 2
    const Cell_geometry ga = geometry(a), gb = geometry(b);
    if(certainly_separated(ga, gb) || certainly_separated_by_edge_pairs(ga, gb))
      return false;
    tetrahedra_of(a_id, a, tetrahedra_a_);
    tetrahedra_of(b_id, b, tetrahedra_b_);
    const auto do_intersect = gt_.do_intersect_3_object();
    for(const auto& ta : tetrahedra_a_)
      for(const auto& tb : tetrahedra_b_)
        if(do_intersect(tetrahedron(ta), tetrahedron(tb)))
          return true;
    return false;
  }

  // Does the cell meet the boundary triangle anywhere but in their shared vertices' simplex?
  bool face_part_meets_cell(const Face_part& part, std::size_t cell_id)
  {
    const Cell_vertices c = cell_vertices(mesh_, numbering_, cell_id);
    const auto& f = part.vertices;
    int number_shared = 0;
    for(Vertex_index v : f)
      number_shared += is_vertex_of(c, v);
    if(number_shared == 3)
      // A face of the cell, or half of one of its quadrilaterals, is the face
      // checks' business; any other triangle on three vertices of the cell
      // runs through its inside.
      return !is_on_a_face_of(c, f);

    const std::array<Point, 3> face_points{{mesh_.point(f[0]), mesh_.point(f[1]), mesh_.point(f[2])}};
    if(number_shared == 0) {
      Cell_geometry face;
      face.number_of_points = 3;
      for(int k = 0; k < 3; ++k)
        face.points[k] = Vector_3d::from_point(face_points[k]);
      const Vector_3d normal = (face.points[1] - face.points[0]).cross(face.points[2] - face.points[0]);
      face.normals[face.number_of_normals++] = normal; // the cell may lie on either side of a face
      face.normals[face.number_of_normals++] = -normal;
      if(certainly_separated(face, geometry(c)))
        return false;
    } else {
      const int verdict = decide_by_the_face_plane(f, face_points, c);
      if(verdict >= 0)
        return verdict == 1;
    }
    return face_meets_split_tetrahedra(f, face_points, cell_id, c);
  }

  // With the cell on one closed side of the face's plane, the cell meets the
  // plane exactly in the convex hull of its vertices on it: compare that with
  // the face. Returns 1 (they cross), 0 (legal contact) or -1 (undecided).
  int decide_by_the_face_plane(const std::array<Vertex_index, 3>& f, const std::array<Point, 3>& face_points,
                               const Cell_vertices& c) const
  {
    const auto orientation = gt_.orientation_3_object();
    bool some_positive = false, some_negative = false;
    std::array<int, 6> on_plane;
    int number_on_plane = 0, number_unshared_on_plane = 0;
    for(int k = 0; k < c.size; ++k) {
      const bool shared = c[k] == f[0] || c[k] == f[1] || c[k] == f[2];
      const Orientation o = shared ? COPLANAR : orientation(face_points[0], face_points[1], face_points[2],
                                                            mesh_.point(c[k]));
      some_positive = some_positive || o == POSITIVE;
      some_negative = some_negative || o == NEGATIVE;
      if(o == COPLANAR) {
        on_plane[number_on_plane++] = k;
        number_unshared_on_plane += !shared;
      }
    }
    if(some_positive && some_negative)
      return -1;
    if(number_unshared_on_plane == 0)
      return 0; // the cell touches the plane only at shared vertices
    if(number_on_plane == 1) // one unshared vertex on the plane
      return gt_.do_intersect_3_object()(gt_.construct_triangle_3_object()(face_points[0], face_points[1],
                                                                           face_points[2]),
                                         mesh_.point(c[on_plane[0]]))
               ? 1
               : 0;
    if(number_on_plane == 2) {
      const std::array<Vertex_index, 2> s{{c[on_plane[0]], c[on_plane[1]]}};
      const std::array<Point, 2> sp{{mesh_.point(s[0]), mesh_.point(s[1])}};
      return Contact::meet_properly(Contact::simplex(s, sp), Contact::simplex(f, face_points)) ? 0 : 1;
    }
    // Three or four vertices on the plane: a face of the cell lies in it. Its
    // hull is covered by the triangles on every three of its vertices.
    if(number_on_plane > 4 || !is_on_a_face_of(c, {{c[on_plane[0]], c[on_plane[1]], c[on_plane[2]]}}))
      return -1;
    for(int i = 0; i < number_on_plane; ++i)
      for(int j = i + 1; j < number_on_plane; ++j)
        for(int k = j + 1; k < number_on_plane; ++k) {
          const std::array<Vertex_index, 3> t{{c[on_plane[i]], c[on_plane[j]], c[on_plane[k]]}};
          const std::array<Point, 3> tp{{mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2])}};
          if(gt_.collinear_3_object()(tp[0], tp[1], tp[2]))
            continue;
          if(!Contact::meet_properly(Contact::simplex(f, face_points), Contact::simplex(t, tp)))
            return 1;
        }
    return 0;
  }

  // The triangle meets the cell beyond their shared simplex iff it so meets
  // one of the tetrahedra of the cell's positive split.
  bool face_meets_split_tetrahedra(const std::array<Vertex_index, 3>& f, const std::array<Point, 3>& face_points,
                                   std::size_t cell_id, const Cell_vertices& c)
  {
    static thread_local std::vector<std::array<Vertex_index, 4>> tetrahedra; // tested from several threads
    tetrahedra_of(cell_id, c, tetrahedra);
    const typename Contact::Simplex face = Contact::simplex(f, face_points);
    for(const auto& t : tetrahedra) {
      const std::array<Point, 4> tp{{mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2]), mesh_.point(t[3])}};
      if(!Contact::meet_properly(Contact::simplex(t, tp), face))
        return true;
    }
    return false;
  }

  // Are the three vertices `f` those of a triangular face of the cell, or three of a quadrilateral face?
  static bool is_on_a_face_of(const Cell_vertices& c, const std::array<Vertex_index, 3>& f)
  {
    bool found = false;
    with_faces(c.size, [&](auto faces_tag) {
      using Faces = decltype(faces_tag);
      for(int k = 0; k < Faces::number_of_faces && !found; ++k) {
        const int size = Faces::face[k][3] < 0 ? 3 : 4;
        int hits = 0;
        for(int j = 0; j < size; ++j)
          hits += (c[Faces::face[k][j]] == f[0] || c[Faces::face[k][j]] == f[1] || c[Faces::face[k][j]] == f[2]);
        found = hits == 3;
      }
    });
    return found;
  }

  const Mesh& mesh_;
  const Element_status& status_;
  const Cell_validity_table& validity_;
  const Face_adjacency& adjacency_;
  Cell_numbering numbering_;
  GT gt_;
  std::vector<std::array<Vertex_index, 4>> tetrahedra_a_, tetrahedra_b_;
  Buffer<std::uint32_t> cells_;
  Buffer<Box_3> boxes_;
  bool boxes_made_ = false;
};

/// Reports every pair of vertex-disjoint cells that intersect, and every cell
/// that reaches across a boundary face other than its own.
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_OVERLAP_CHECK_H
