// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The front-ordered check of the layer cells (paper section III): the cells
// are taken layer by layer from the wall; each must be valid and meet the
// quality bounds, and must not cross any boundary face of the domain nor any
// cell already accepted. Two cells of the same layer that cross each other
// are both rejected (the verdict does not depend on the order of the cells,
// so the work splits over threads and stays deterministic).
//
// Candidates come from a spatial index (Dynamic_box_octree: the boundary
// faces, then the accepted cells as they are accepted), never from all
// pairs. Each candidate is decided exactly on simplices: every cell is cut
// into the tetrahedra of one admissible split that is the same on both sides
// of every shared quadrilateral (collapse_columns.h), so that valid layers
// form a simplicial complex and a pair of tetrahedra is legal exactly when
// they "meet properly" (Simplex_contact.h: shared vertices and edges are
// contacts, anything more is a crossing).
//
// Most rounds have no crossing cells at all, and then testing the pairs of
// neighbouring cells is most of the work for nothing. So each round starts
// with a certificate: every cell alone first (valid, within the bounds,
// across no face of the domain), then the degree argument of check_mesh()
// applied to the layer region made of the cells that passed. Its boundary
// (the wall faces, the column tops, the exposed sides) winds around each
// point as many times as cells cover it, and that is at most once unless a
// cell meets a boundary face of another cell in more than what they share.
// Testing each cell against the few boundary faces near it (a column's top
// is near the top cells of its neighbours only) certifies that no two cells
// cross; the verdicts are then those of the front-ordered search, which
// would have found no crossing either. Where the certificate fails, the
// front-ordered search runs and names the crossing cells.
//
// A node that slides on a patch that is not inflated has its column on that
// patch's reference surface, not on its triangles: against the faces of that
// patch, such a vertex (above the wall) is left out of the cell's
// tetrahedra, and what remains of them must not touch the faces at all but
// where they share wall vertices.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_CROSSING_SEARCH_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_CROSSING_SEARCH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Certified_separation.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Dynamic_box_octree.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/cell_tests.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Simplex_contact.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

/// The verdict on one layer cell.
enum class Cell_verdict : std::uint8_t { accepted, invalid, quality, crossing_cell, crossing_boundary, skipped };

template <class K>
class Crossing_search
{
public:
  using Point_3 = typename K::Point_3;
  using Contact = Simplex_contact<K>;
  using Simplex = typename Contact::Simplex;

  /// A boundary face of the domain, its vertices known by id: a stack vertex
  /// number for the nodes' wall vertices, and other ids for other surface vertices.
  struct Domain_face
  {
    std::array<std::uint32_t, 3> id;
    std::array<const Point_3*, 3> point;
    Patch_id patch;
  };

  /// `points`: the stack's points (numbered `layer * number_of_nodes + node`);
  /// `sliding[node]`: the (at most two) patches that node slides on, -1 for none.
  Crossing_search(const std::vector<Point_3>& points, std::size_t number_of_nodes,
                  const std::vector<std::array<Patch_id, 2>>& sliding, std::vector<Domain_face> faces, bool parallel)
    : points_(points), number_of_nodes_(number_of_nodes), sliding_(sliding), faces_(std::move(faces)),
      parallel_(parallel)
  {
    // The test against the domain's faces leaves out the vertices that slide on a face's patch; where
    // nodes slide on a patch that carries wall faces (an apron's), the certificate tests the wall faces too.
    std::vector<Patch_id> slid_on;
    for(const auto& s : sliding_)
      for(Patch_id p : s)
        if(p >= 0)
          slid_on.push_back(p);
    std::sort(slid_on.begin(), slid_on.end());
    for(const Domain_face& f : faces_)
      if(f.id[0] < number_of_nodes_ && f.id[1] < number_of_nodes_ && f.id[2] < number_of_nodes_ &&
         std::binary_search(slid_on.begin(), slid_on.end(), f.patch))
        walls_in_certificate_ = true;
  }

  std::size_t number_of_exact_tests() const { return exact_tests_; }

  /// Judges `cells`, sorted by layer, and returns one verdict per cell. The
  /// cells above a rejected cell of their column (of `number_of_columns`)
  /// go with it and are not looked at (`skipped`).
  ///
  /// First each cell alone (valid, within the bounds, across no boundary
  /// face); then, for the cells that pass and stand on passing cells, the
  /// certificate that no two of them cross (`no_crossing_cells()`). Where
  /// the certificate holds, the verdicts are those of the front-ordered
  /// search, which rejects no other cell; where it fails, the front-ordered
  /// search decides, layer by layer, which cells cross.
  std::vector<Cell_verdict> run(const std::vector<Layer_cell>& cells, std::size_t number_of_columns,
                                const Quality_bounds& bounds)
  {
    prepare(cells, number_of_columns);
    std::vector<Cell_verdict> verdict = judge_alone(cells, number_of_columns, bounds);
    if(no_crossing_cells(cells, verdict)) {
      ++certified_rounds_;
      return verdict;
    }
    return front_ordered(cells, number_of_columns, verdict);
  }

  /// The rounds (calls of run()) that the certificate settled.
  int number_of_certified_rounds() const { return certified_rounds_; }

private:
  // The splits and boxes of the cells, the cells of each column (in layer order) and the box around them;
  // the octree holds the boundary faces of the domain.
  void prepare(const std::vector<Layer_cell>& cells, std::size_t number_of_columns)
  {
    split_.resize(cells.size());
    split_size_.resize(cells.size());
    boxes_.resize(cells.size());
    Box_3 domain;
    bool first = true;
    auto extend = [&](const Point_3& p) {
      const Box_3 b = Box_3::around<Point_3>({&p});
      if(first)
        domain = b;
      else
        domain.extend(b);
      first = false;
    };
    for(const Domain_face& f : faces_)
      for(const Point_3* p : f.point)
        extend(*p);
    for(const Layer_cell& c : cells)
      for(int k = 0; k < c.size; ++k)
        extend(points_[c.vertices[std::size_t(k)]]);
    domain_ = domain;
    octree_.reset(domain);
    face_boxes_.resize(faces_.size());
    for(std::size_t f = 0; f < faces_.size(); ++f) {
      face_boxes_[f] = Box_3::around<Point_3>({faces_[f].point[0], faces_[f].point[1], faces_[f].point[2]});
      octree_.insert(Dynamic_box_octree::Id(f), face_boxes_[f]);
    }
    for_each_index(0, cells.size(), [&](std::size_t i) {
      const Layer_cell& c = cells[i];
      split_size_[i] = std::uint8_t(consistent_split(c, split_[i]));
      Box_3 b = Box_3::around<Point_3>({&points_[c.vertices[0]]});
      for(int k = 1; k < c.size; ++k)
        b.extend(Box_3::around<Point_3>({&points_[c.vertices[std::size_t(k)]]}));
      boxes_[i] = b;
    }, parallel_);
    // the cells of each column, in layer order (the order of `cells`)
    column_start_.assign(number_of_columns + 1, 0);
    for(const Layer_cell& c : cells)
      ++column_start_[std::size_t(c.column) + 1];
    for(std::size_t c = 0; c < number_of_columns; ++c)
      column_start_[c + 1] += column_start_[c];
    column_cells_.resize(cells.size());
    std::vector<std::uint32_t> next(column_start_.begin(), column_start_.end() - 1);
    for(std::size_t i = 0; i < cells.size(); ++i)
      column_cells_[next[cells[i].column]++] = std::uint32_t(i);
    column_boxes_.resize(number_of_columns);
    for_each_index(0, number_of_columns, [&](std::size_t c) {
      for(std::uint32_t k = column_start_[c]; k < column_start_[c + 1]; ++k)
        if(k == column_start_[c])
          column_boxes_[c] = boxes_[column_cells_[k]];
        else
          column_boxes_[c].extend(boxes_[column_cells_[k]]);
    }, parallel_);
  }

  // Calls `f(i, near)` for the cells `i` of each column, lowest first, with `near` the ids that `index`
  // holds around the column (a superset of those around the cell): one query per column, not per cell.
  // Columns run in parallel; `near` is the column's own.
  template <class F>
  void for_each_cell_by_column(const Dynamic_box_octree& index, const F& f) const
  {
    for_each_index(0, column_boxes_.size(), [&](std::size_t c) {
      if(column_start_[c] == column_start_[c + 1])
        return;
      static thread_local std::vector<Dynamic_box_octree::Id> near;
      near.clear();
      index.for_each_overlapping(column_boxes_[c], [&](Dynamic_box_octree::Id id) { near.push_back(id); });
      for(std::uint32_t k = column_start_[c]; k < column_start_[c + 1]; ++k)
        f(std::size_t(column_cells_[k]), near);
    }, parallel_);
  }

  // Every cell on its own (as the front-ordered search judges it before it looks at other cells), then the
  // cells above a rejected one skipped.
  std::vector<Cell_verdict> judge_alone(const std::vector<Layer_cell>& cells, std::size_t number_of_columns,
                                        const Quality_bounds& bounds)
  {
    std::vector<Cell_verdict> verdict(cells.size(), Cell_verdict::accepted);
    std::vector<std::uint32_t> tests(cells.size(), 0);
    for_each_cell_by_column(octree_, [&](std::size_t i, const std::vector<Dynamic_box_octree::Id>& near) {
      const Layer_cell& c = cells[i];
      if(!is_valid_cell<K>(c, points_)) {
        verdict[i] = Cell_verdict::invalid;
        return;
      }
      if(!meets_bounds(measure_cell<K>(c, points_, bounds.min_split_dihedral_angle > 0), bounds)) {
        verdict[i] = Cell_verdict::quality;
        return;
      }
      for(Dynamic_box_octree::Id id : near)
        if(face_boxes_[id].overlaps(boxes_[i])) {
          ++tests[i];
          if(cell_crosses_face(i, faces_[id])) {
            verdict[i] = Cell_verdict::crossing_boundary;
            return;
          }
        }
    });
    for(std::uint32_t t : tests)
      exact_tests_ += t;
    std::vector<char> column_rejected(number_of_columns, 0);
    for(std::size_t begin = 0, end = 0; begin < cells.size(); begin = end) {
      while(end < cells.size() && cells[end].layer == cells[begin].layer)
        ++end;
      for(std::size_t i = begin; i < end; ++i)
        if(column_rejected[cells[i].column])
          verdict[i] = Cell_verdict::skipped;
      for(std::size_t i = begin; i < end; ++i)
        if(verdict[i] != Cell_verdict::accepted)
          column_rejected[cells[i].column] = 1;
    }
    return verdict;
  }

  // A face of a tetrahedron of the split of a cell: its vertices in increasing order (the first two packed
  // in `low`), the cell, and whether the face oriented out of its (positive) tetrahedron is an even
  // permutation of the sorted vertices (the lowest bit of `cell_and_parity`).
  struct Split_face
  {
    std::uint64_t low;
    std::uint32_t high;
    std::uint32_t cell_and_parity;
    bool operator<(const Split_face& o) const
    {
      return low != o.low ? low < o.low : (high != o.high ? high < o.high : cell_and_parity < o.cell_and_parity);
    }
    bool same_vertices(const Split_face& o) const { return low == o.low && high == o.high; }
    std::uint32_t cell() const { return cell_and_parity >> 1; }
    bool even() const { return (cell_and_parity & 1) != 0; }
    std::array<std::uint32_t, 3> vertices() const { return {{std::uint32_t(low >> 32), std::uint32_t(low), high}}; }
  };

  // The certificate that no two accepted cells cross, from the degree argument of check_mesh(): the
  // tetrahedra of the accepted cells' splits are all positive (the cells are valid); add their boundaries
  // as 2-chains and the faces shared by two tetrahedra cancel (they must have them on opposite sides),
  // leaving the boundary of the layer region (the wall faces, the column tops, the sides left exposed).
  // The number of cells covering a point is the winding number of that boundary about it, and it is at
  // most one unless some cell meets a boundary face of another cell in more than what they share. So the
  // cells are tested against the boundary faces, not against each other: a few faces near each cell,
  // where the front-ordered search tests every cell near it.
  // True if the certificate holds (then no accepted cell crosses another, as the front-ordered search
  // would find); false if it cannot be given (a face on three tetrahedra, two on the same side of a face,
  // a cell meeting a foreign boundary face), and the front-ordered search is to decide.
  bool no_crossing_cells(const std::vector<Layer_cell>& cells, const std::vector<Cell_verdict>& verdict)
  {
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}; // out of a positive tetrahedron
    std::vector<Split_face> faces;
    faces.reserve(8 * cells.size());
    for(std::size_t i = 0; i < cells.size(); ++i) {
      if(verdict[i] != Cell_verdict::accepted)
        continue;
      std::array<Split_face, 12> own;
      int count = 0;
      for(int t = 0; t < split_size_[i]; ++t) {
        const auto& tet = split_[i][std::size_t(t)];
        for(const auto& f : face) {
          std::array<std::uint32_t, 3> v{{std::uint32_t(tet[std::size_t(f[0])]), std::uint32_t(tet[std::size_t(f[1])]),
                                          std::uint32_t(tet[std::size_t(f[2])])}};
          // sort the three, counting the swaps: their parity is the orientation against the sorted order
          bool even = true;
          if(v[0] > v[1]) { std::swap(v[0], v[1]); even = !even; }
          if(v[1] > v[2]) { std::swap(v[1], v[2]); even = !even; }
          if(v[0] > v[1]) { std::swap(v[0], v[1]); even = !even; }
          own[std::size_t(count++)] =
            Split_face{(std::uint64_t(v[0]) << 32) | v[1], v[2], (std::uint32_t(i) << 1) | (even ? 1u : 0u)};
        }
      }
      // the faces between two tetrahedra of the cell cancel (opposite sides: the cell is valid)
      std::sort(own.begin(), own.begin() + count);
      for(int a = 0; a < count;) {
        if(a + 1 < count && own[std::size_t(a)].same_vertices(own[std::size_t(a + 1)]) &&
           own[std::size_t(a)].even() != own[std::size_t(a + 1)].even()) {
          a += 2;
          continue;
        }
        faces.push_back(own[std::size_t(a++)]);
      }
    }
    sort_in_parallel(faces.begin(), faces.end(), parallel_); // a total order
    std::vector<std::size_t> boundary; // indices into faces
    for(std::size_t i = 0, j = 0; i < faces.size(); i = j) {
      while(j < faces.size() && faces[j].same_vertices(faces[i]))
        ++j;
      if(j - i > 2 || (j - i == 2 && faces[i].even() == faces[i + 1].even()))
        return false; // three tetrahedra on one face, or two on the same side of it: they overlap
      // a wall face is a face of the domain, which every cell was tested against (judge_alone())
      if(j - i == 1 && (walls_in_certificate_ || faces[i].high >= number_of_nodes_))
        boundary.push_back(i);
    }
    Dynamic_box_octree index;
    index.reset(domain_);
    std::vector<Box_3> boundary_box(boundary.size());
    for(std::size_t b = 0; b < boundary.size(); ++b) {
      const auto v = faces[boundary[b]].vertices();
      boundary_box[b] = Box_3::around<Point_3>({&points_[v[0]], &points_[v[1]], &points_[v[2]]});
      index.insert(Dynamic_box_octree::Id(b), boundary_box[b]);
    }
    std::atomic<bool> crossing(false);
    std::vector<std::uint32_t> tests(cells.size(), 0);
    for_each_cell_by_column(index, [&](std::size_t i, const std::vector<Dynamic_box_octree::Id>& near) {
      if(verdict[i] != Cell_verdict::accepted || crossing.load(std::memory_order_relaxed))
        return;
      for(Dynamic_box_octree::Id id : near) {
        const Split_face& f = faces[boundary[id]];
        if(f.cell() == i || !boundary_box[id].overlaps(boxes_[i]))
          continue; // a cell's own boundary faces meet it properly: it is valid
        ++tests[i];
        Simplex s;
        for(std::uint32_t v : f.vertices())
          s.push_back(v, &points_[v]);
        for(int t = 0; t < split_size_[i]; ++t)
          if(!meet_properly(tetrahedron(i, t), s)) {
            crossing.store(true, std::memory_order_relaxed);
            return;
          }
      }
    });
    for(std::uint32_t t : tests)
      exact_tests_ += t;
    return !crossing.load();
  }

  // The front-ordered search (paper section III), for the rounds the certificate does not settle: each cell
  // as it was judged alone (`alone`), and then against the accepted cells of the layers below.
  std::vector<Cell_verdict> front_ordered(const std::vector<Layer_cell>& cells, std::size_t number_of_columns,
                                          const std::vector<Cell_verdict>& alone)
  {
    std::vector<char> column_rejected(number_of_columns, 0);
    const std::size_t F = faces_.size();
    std::vector<Cell_verdict> verdict(cells.size(), Cell_verdict::accepted);
    std::vector<std::uint32_t> tests(cells.size(), 0);
    std::size_t begin = 0;
    while(begin < cells.size()) {
      std::size_t end = begin;
      while(end < cells.size() && cells[end].layer == cells[begin].layer)
        ++end;
      // 1. alone (valid, within the bounds, across no boundary face), and against the accepted cells below
      for_each_index(begin, end, [&](std::size_t i) {
        const Layer_cell& c = cells[i];
        if(column_rejected[c.column]) {
          verdict[i] = Cell_verdict::skipped;
          return;
        }
        if(alone[i] != Cell_verdict::accepted) {
          verdict[i] = alone[i];
          return;
        }
        bool crossing_cell = false;
        octree_.for_each_overlapping(boxes_[i], [&](Dynamic_box_octree::Id id) {
          if(crossing_cell || id < F)
            return;
          ++tests[i];
          crossing_cell = cells_cross(i, id - F);
        });
        if(crossing_cell)
          verdict[i] = Cell_verdict::crossing_cell;
      }, parallel_);
      // 2. the survivors of this layer against each other
      for(std::size_t i = begin; i < end; ++i)
        if(verdict[i] == Cell_verdict::accepted)
          octree_.insert(Dynamic_box_octree::Id(F + i), boxes_[i]);
      // each pair once (the later cell tests the earlier); the first crossing partner of each cell
      std::vector<std::size_t> partner(end - begin, no_partner);
      for_each_index(begin, end, [&](std::size_t i) {
        if(verdict[i] != Cell_verdict::accepted)
          return;
        octree_.for_each_overlapping(boxes_[i], [&](Dynamic_box_octree::Id id) {
          if(partner[i - begin] != no_partner || id < F + begin || id >= F + i)
            return;
          ++tests[i];
          if(cells_cross(i, id - F))
            partner[i - begin] = id - F;
        });
      }, parallel_);
      std::vector<char> crossed(end - begin, 0);
      for(std::size_t i = begin; i < end; ++i)
        if(partner[i - begin] != no_partner)
          crossed[i - begin] = crossed[partner[i - begin] - begin] = 1;
      for(std::size_t i = begin; i < end; ++i)
        if(crossed[i - begin]) {
          verdict[i] = Cell_verdict::crossing_cell;
          octree_.remove(Dynamic_box_octree::Id(F + i));
        }
      for(std::size_t i = begin; i < end; ++i)
        if(verdict[i] != Cell_verdict::accepted)
          column_rejected[cells[i].column] = 1;
      begin = end;
    }
    for(std::uint32_t t : tests)
      exact_tests_ += t;
    return verdict;
  }

  static constexpr std::size_t no_partner = std::size_t(-1);

  Simplex tetrahedron(std::size_t cell, int t) const
  {
    Simplex s;
    for(Vertex_index v : split_[cell][std::size_t(t)])
      s.push_back(std::uint32_t(v), &points_[v]);
    return s;
  }

  bool cells_cross(std::size_t a, std::size_t b) const
  {
    for(int i = 0; i < split_size_[a]; ++i) {
      const Simplex ta = tetrahedron(a, i);
      for(int j = 0; j < split_size_[b]; ++j)
        if(!meet_properly(ta, tetrahedron(b, j)))
          return true;
    }
    return false;
  }

  // Simplex_contact::meet_properly, after two cheap arguments that settle most pairs
  // of neighbouring cells: for disjoint vertex sets, a certified floating-point
  // separating plane; for shared vertices, a face plane of one (positive)
  // tetrahedron through all of them with the other's remaining vertices strictly
  // beyond it (exact orientations), so they meet in the shared face only.
  static bool meet_properly(const Simplex& a, const Simplex& b)
  {
    int shared = 0;
    for(int i = 0; i < a.size; ++i)
      for(int j = 0; j < b.size; ++j)
        shared += a.id[std::size_t(i)] == b.id[std::size_t(j)] ? 1 : 0;
    if(shared == 0) {
      if(certainly_apart(a, b))
        return true;
    } else if((a.size == 4 && face_separates(a, b)) || (b.size == 4 && face_separates(b, a)))
      return true;
    return Contact::meet_properly(a, b);
  }

  static bool shares(const Simplex& s, std::uint32_t id)
  {
    for(int i = 0; i < s.size; ++i)
      if(s.id[std::size_t(i)] == id)
        return true;
    return false;
  }

  // `t` a positive tetrahedron (every cell checked here is valid, and the
  // tetrahedra of its splits are positive).
  static bool face_separates(const Simplex& t, const Simplex& s)
  {
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}; // out of a positive tetrahedron
    for(int k = 0; k < 4; ++k) {
      if(shares(s, t.id[std::size_t(k)]))
        continue; // the face opposite k must hold every shared vertex
      bool beyond = true;
      for(int i = 0; i < s.size && beyond; ++i)
        if(!shares(t, s.id[std::size_t(i)]))
          beyond = CGAL::orientation(t[face[k][0]], t[face[k][1]], t[face[k][2]], s[i]) == CGAL::POSITIVE;
      if(beyond)
        return true;
    }
    return false;
  }

  static bool certainly_apart(const Simplex& a, const Simplex& b)
  {
    std::array<Vector_3d, 4> pa, pb;
    for(int i = 0; i < a.size; ++i)
      pa[std::size_t(i)] = Vector_3d::from_point(a[i]);
    for(int i = 0; i < b.size; ++i)
      pb[std::size_t(i)] = Vector_3d::from_point(b[i]);
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    const auto along_faces = [&](const std::array<Vector_3d, 4>& p, int size) {
      const int faces = size == 4 ? 4 : (size == 3 ? 1 : 0);
      for(int f = 0; f < faces; ++f) {
        const int* v = size == 4 ? face[f] : face[3];
        const Vector_3d n = (p[std::size_t(v[1])] - p[std::size_t(v[0])]).cross(p[std::size_t(v[2])] - p[std::size_t(v[0])]);
        if(certainly_separated_along(n, pa.data(), a.size, pb.data(), b.size))
          return true;
      }
      return false;
    };
    return along_faces(pa, a.size) || along_faces(pb, b.size);
  }

  bool slides_on(Vertex_index v, Patch_id patch) const
  {
    if(std::size_t(v) < number_of_nodes_)
      return false; // a wall vertex is a vertex of the surface mesh: shared by id
    const auto& s = sliding_[std::size_t(v) % number_of_nodes_];
    return s[0] == patch || s[1] == patch;
  }

  bool cell_crosses_face(std::size_t cell, const Domain_face& face) const
  {
    Simplex f;
    for(int k = 0; k < 3; ++k)
      f.push_back(face.id[std::size_t(k)], face.point[std::size_t(k)]);
    for(int t = 0; t < split_size_[cell]; ++t) {
      Simplex s;
      for(Vertex_index v : split_[cell][std::size_t(t)])
        if(!slides_on(v, face.patch))
          s.push_back(std::uint32_t(v), &points_[v]);
      if(s.size > 0 && !meet_properly(s, f))
        return true;
    }
    return false;
  }

  const std::vector<Point_3>& points_;
  std::size_t number_of_nodes_;
  const std::vector<std::array<Patch_id, 2>>& sliding_;
  std::vector<Domain_face> faces_;
  bool parallel_;
  Dynamic_box_octree octree_;
  Box_3 domain_;
  bool walls_in_certificate_ = false;
  int certified_rounds_ = 0;
  std::vector<std::array<std::array<Vertex_index, 4>, 3>> split_;
  std::vector<std::uint8_t> split_size_;
  std::vector<Box_3> boxes_;
  std::vector<Box_3> face_boxes_;             // of faces_
  std::vector<std::uint32_t> column_start_;   // the cells of column c: column_cells_[column_start_[c] ...]
  std::vector<std::uint32_t> column_cells_;
  std::vector<Box_3> column_boxes_;
  std::size_t exact_tests_ = 0;
};

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_CROSSING_SEARCH_H
