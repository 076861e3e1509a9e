// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Face conformity, decided on vertex indices alone: every cell face is shared
// by exactly two cells (triangle with triangle, quadrilateral with the same
// quadrilateral, in opposite orientations), or by one cell and one boundary
// face. All faces are sorted by their vertex sets, so the check finds every
// face a given face could be paired with: bucketed by their least vertex
// (a counting sort), then each bucket sorted on its own, on all cores where
// TBB is (the same total order as one sort, whatever the number of threads).
// Its by-product, the face adjacency, feeds the quality figures.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_FACE_CONFORMITY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_FACE_CONFORMITY_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_elements.h>

#include <CGAL/Semistructured_mesh_3/internal/Buffer_allocator.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// A face shared by two cells; the owner is the cell of lower number.
struct Interior_face
{
  std::uint32_t owner, neighbour;
  std::uint8_t owner_face, neighbour_face; // local face indices (Cell_faces)
};

/// A boundary face lying on a cell face.
struct Boundary_face_on_cell
{
  std::uint32_t cell;
  std::uint8_t cell_face;
  std::uint8_t number_of_vertices;
  std::uint32_t boundary_face; // index among the boundary triangles or quadrilaterals
};

struct Face_adjacency
{
  std::vector<Interior_face> interior;
  std::vector<Boundary_face_on_cell> boundary;
  /// Whether each boundary face ([0] triangles, [1] quadrilaterals) runs
  /// opposite to the cell face it lies on, i.e. points into the domain.
  std::vector<char> inward[2];
};

constexpr Vertex_index no_vertex = (std::numeric_limits<Vertex_index>::max)();

/// One face of a cell or one boundary face, keyed by its sorted vertices.
struct Face_record
{
  std::array<Vertex_index, 4> key; // sorted; a triangle ends with no_vertex
  std::uint32_t element;           // cell number, or boundary face index
  std::uint8_t local_face;         // local face of the cell (0 for a boundary face)
  std::uint8_t source;             // 0 cell face, 3 boundary triangle, 4 boundary quadrilateral
  std::uint8_t size;               // 3 or 4
  // Which cycle through the key's vertices the face is, as the face lists them: for a triangle
  // the parity of that cycle against (key[0], key[1], key[2]); for a quadrilateral twice the
  // position in the key of the vertex opposite key[0] (1 to 3: which of the three polygons on
  // those vertices), plus one if key[0] is followed by the later of its two neighbours.
  std::uint8_t cycle;

  bool is_boundary() const { return source != 0; }
  // The keys' lexicographic order, on two 64-bit words each (not a call to memcmp per comparison).
  static std::uint64_t high(const std::array<Vertex_index, 4>& k) { return std::uint64_t(k[0]) << 32 | k[1]; }
  static std::uint64_t low(const std::array<Vertex_index, 4>& k) { return std::uint64_t(k[2]) << 32 | k[3]; }
  static bool key_less(const std::array<Vertex_index, 4>& a, const std::array<Vertex_index, 4>& b)
  {
    return high(a) != high(b) ? high(a) < high(b) : low(a) < low(b);
  }
  static bool same_key(const std::array<Vertex_index, 4>& a, const std::array<Vertex_index, 4>& b)
  {
    return high(a) == high(b) && low(a) == low(b);
  }
  friend bool operator<(const Face_record& a, const Face_record& b)
  {
    if(!same_key(a.key, b.key))
      return key_less(a.key, b.key);
    if(a.source != b.source)
      return a.source < b.source;
    if(a.element != b.element)
      return a.element < b.element;
    return a.local_face < b.local_face;
  }
};

using Face_records = Buffer<Face_record>;

/// The vertices of local face `f` of cell `c`, in the outward order of Cell_faces.
template <int N>
int cell_face_vertices(const Cell<N>& c, int f, std::array<Vertex_index, 4>& out)
{
  using Faces = Cell_faces<N>;
  const int n = Faces::face[f][3] < 0 ? 3 : 4;
  for(int k = 0; k < n; ++k)
    out[k] = c.vertices[Faces::face[f][k]];
  if(n == 3)
    out[3] = no_vertex;
  return n;
}

template <class Mesh>
class Face_conformity_checker
{
public:
  Face_conformity_checker(const Mesh& mesh, const Element_status& status)
    : mesh_(mesh), status_(status), numbering_(mesh)
  {
  }

  Face_adjacency run(Defect_collector& defects, std::vector<std::string>& warnings)
  {
    collect_records();
    sort_records();
    find_groups();
    handled_.assign(records_.size(), 0);

    find_triangles_on_half_quadrilaterals(defects);
    return match_groups(defects, warnings);
  }

  /// "face 2 of prism 7 (vertices 1 2 5 4)" or "boundary triangle 3 (vertices 0 2 1)".
  std::string describe(const Face_record& r) const
  {
    if(r.is_boundary())
      return describe_boundary_face(mesh_, r.size, r.element);
    std::array<Vertex_index, 4> v;
    oriented_vertices(r, v);
    std::ostringstream out;
    out << "face " << int(r.local_face) << ' ';
    write_vertices(out, v, r.size);
    out << " of " << describe_cell(mesh_, numbering_.type(r.element), numbering_.index(r.element));
    return out.str();
  }

private:
  static Face_record make_record(const std::array<Vertex_index, 4>& oriented, int n, std::uint32_t element,
                                 int local_face, int source)
  {
    Face_record r;
    r.key = oriented;
    for(int i = 1; i < n; ++i) // an insertion sort of three or four
      for(int j = i; j > 0 && r.key[std::size_t(j)] < r.key[std::size_t(j - 1)]; --j)
        std::swap(r.key[std::size_t(j)], r.key[std::size_t(j - 1)]);
    r.element = element;
    r.local_face = std::uint8_t(local_face);
    r.source = std::uint8_t(source);
    r.size = std::uint8_t(n);
    r.cycle = cycle_of(oriented, n, r.key);
    return r;
  }

  // Face_record::cycle of the face listed as `v` (distinct vertices) with sorted vertices `key`.
  static std::uint8_t cycle_of(const std::array<Vertex_index, 4>& v, int n, const std::array<Vertex_index, 4>& key)
  {
    int first = 0; // where key[0] is in the cycle
    for(int k = 1; k < n; ++k)
      if(v[std::size_t(k)] < v[std::size_t(first)])
        first = k;
    const Vertex_index next = v[std::size_t((first + 1) % n)], previous = v[std::size_t((first + n - 1) % n)];
    if(n == 3)
      return next == key[1] ? 0 : 1;
    const Vertex_index opposite = v[std::size_t((first + 2) % 4)];
    const int position = opposite == key[1] ? 1 : (opposite == key[2] ? 2 : 3);
    return std::uint8_t(2 * position + (next > previous ? 1 : 0));
  }

  // group_begin_: where each run of records with one key begins, and the end.
  void find_groups()
  {
    const std::size_t n = records_.size();
    compact_in_order(
      n, [&](std::size_t i) { return i == 0 || !Face_record::same_key(records_[i].key, records_[i - 1].key); },
      [&](std::size_t m) { group_begin_.resize(m + 1); }, [&](std::size_t i, std::size_t k) { group_begin_[k] = i; });
    group_begin_.back() = n;
  }

  std::size_t number_of_groups() const { return group_begin_.size() - 1; }

  static constexpr std::uint8_t no_source = 255; // a slot of an element that cannot be read

  // Every face of every readable cell and every readable boundary face, in fixed slots (element by
  // element, on all cores where TBB is); the slots of unreadable elements are marked `no_source`.
  void collect_records()
  {
    records_.clear();
    std::size_t total = 0;
    for_each_cell_type([&](auto n) {
      constexpr int N = decltype(n)::value;
      total += std::size_t(Cell_faces<N>::number_of_faces) * mesh_.template cells<N>().size();
    });
    total += mesh_.number_of_boundary_faces();
    records_.resize(total);
    std::size_t base = 0;
    for_each_cell_type([&](auto n) {
      constexpr int N = decltype(n)::value;
      constexpr int F = Cell_faces<N>::number_of_faces;
      const auto& cells = mesh_.template cells<N>();
      for_each_index(0, cells.size(), [&](std::size_t i) {
        const std::size_t id = numbering_.template id<N>(i);
        const bool ok = status_.cell_ok(id);
        for(int f = 0; f < F; ++f) {
          Face_record& r = records_[base + std::size_t(F) * i + std::size_t(f)];
          if(!ok) {
            r.source = no_source;
            continue;
          }
          std::array<Vertex_index, 4> v;
          const int size = cell_face_vertices(cells[i], f, v);
          r = make_record(v, size, std::uint32_t(id), f, 0);
        }
      }, true);
      base += std::size_t(F) * cells.size();
    });
    auto boundary = [&](const auto& faces, int n) {
      for_each_index(0, faces.size(), [&](std::size_t i) {
        Face_record& r = records_[base + i];
        if(!status_.boundary_ok(n, i)) {
          r.source = no_source;
          return;
        }
        std::array<Vertex_index, 4> v{{no_vertex, no_vertex, no_vertex, no_vertex}};
        for(int k = 0; k < n; ++k)
          v[k] = faces[i].vertices[k];
        r = make_record(v, n, std::uint32_t(i), 0, n);
      }, true);
      base += faces.size();
    };
    boundary(mesh_.boundary_triangles(), 3);
    boundary(mesh_.boundary_quadrilaterals(), 4);
  }

  // The records in the order of Face_record's operator< (the unreadable slots dropped): a counting sort on
  // the least vertex (key[0]), then each bucket sorted. bucket_begin_[v] is where the keys starting with v begin.
  // The counting sort runs on all cores in a fixed number of chunks of slots, each writing its records after
  // those of the chunks before it: the order within a bucket is that of the slots, whatever the threads.
  void sort_records()
  {
    const std::size_t V = mesh_.number_of_vertices();
    const std::size_t n = records_.size();
    const std::size_t chunks = n < (std::size_t(1) << 16) ? 1 : 8;
    const auto chunk_begin = [&](std::size_t c) { return n * c / chunks; };
    std::vector<std::vector<std::size_t>> place(chunks);
    for_each_index(0, chunks, [&](std::size_t c) {
      std::vector<std::size_t>& count = place[c];
      count.assign(V, 0);
      for(std::size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i)
        if(records_[i].source != no_source)
          ++count[records_[i].key[0]];
    }, true, 1);
    // place[c][v]: where chunk c writes its first record of bucket v
    bucket_begin_.assign(V + 1, 0);
    std::size_t total = 0;
    for(std::size_t v = 0; v < V; ++v) {
      bucket_begin_[v] = total;
      for(std::size_t c = 0; c < chunks; ++c) {
        const std::size_t k = place[c][v];
        place[c][v] = total;
        total += k;
      }
    }
    bucket_begin_[V] = total;
    Face_records sorted(total);
    for_each_index(0, chunks, [&](std::size_t c) {
      std::vector<std::size_t>& next = place[c];
      for(std::size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i)
        if(records_[i].source != no_source)
          sorted[next[records_[i].key[0]]++] = records_[i];
    }, true, 1);
    records_.swap(sorted);
    Face_record* const data = records_.data();
    for_each_index(0, V, [&](std::size_t v) {
      // most buckets hold a few records: insertion sort
      Face_record* const first = data + bucket_begin_[v];
      Face_record* const last = data + bucket_begin_[v + 1];
      if(last - first > 32) {
        std::sort(first, last);
        return;
      }
      for(Face_record* i = first + 1; i < last; ++i)
        for(Face_record* j = i; j > first && *j < *(j - 1); --j)
          std::swap(*j, *(j - 1));
    }, true);
  }

  void oriented_vertices(const Face_record& r, std::array<Vertex_index, 4>& v) const
  {
    v = {{no_vertex, no_vertex, no_vertex, no_vertex}};
    if(r.source == 3) {
      const auto& f = mesh_.boundary_triangles()[r.element].vertices;
      std::copy(f.begin(), f.end(), v.begin());
      return;
    }
    if(r.source == 4) {
      v = mesh_.boundary_quadrilaterals()[r.element].vertices;
      return;
    }
    const std::size_t index = numbering_.index(r.element);
    switch(numbering_.type(r.element)) {
    case Cell_type::tetrahedron: cell_face_vertices(mesh_.tetrahedra()[index], r.local_face, v); break;
    case Cell_type::pyramid: cell_face_vertices(mesh_.pyramids()[index], r.local_face, v); break;
    default: cell_face_vertices(mesh_.prisms()[index], r.local_face, v); break;
    }
  }

  enum class Relative_orientation { same, opposite, different_polygon };

  // Two cycles over the same vertex set: the same cycle, the reversed cycle,
  // or (quadrilaterals only) another polygon on the same four vertices.
  static Relative_orientation compare(const Face_record& a, const Face_record& b)
  {
    if(a.size == 4 && (a.cycle >> 1) != (b.cycle >> 1))
      return Relative_orientation::different_polygon;
    return a.cycle == b.cycle ? Relative_orientation::same : Relative_orientation::opposite;
  }

  // The first record of the group with `key` (in the bucket of its least vertex), or -1.
  std::size_t find_group(const std::array<Vertex_index, 4>& key) const
  {
    const auto begin = records_.begin() + std::ptrdiff_t(bucket_begin_[key[0]]),
               end = records_.begin() + std::ptrdiff_t(bucket_begin_[std::size_t(key[0]) + 1]);
    auto it = std::lower_bound(begin, end, key,
                               [](const Face_record& r, const std::array<Vertex_index, 4>& k) {
                                 return Face_record::key_less(r.key, k);
                               });
    if(it == end || !Face_record::same_key(it->key, key))
      return std::size_t(-1);
    return std::size_t(it - records_.begin());
  }

  // A triangle whose three vertices are three of a quadrilateral's four
  // covers half of it: the quadrilateral's other half is hanging. Both
  // groups are then reported here and not again as open faces.
  void find_triangles_on_half_quadrilaterals(Defect_collector& defects)
  {
    const std::size_t groups = number_of_groups(), chunks = number_of_chunks(groups);
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> found(chunks); // (quadrilateral group, triangle)
    for_each_index(0, chunks, [&](std::size_t c) {
      for(std::size_t g = chunk_begin(groups, chunks, c); g < chunk_begin(groups, chunks, c + 1); ++g) {
        const Face_record& quad = records_[group_begin_[g]];
        if(quad.size != 4)
          continue;
        for(int skip = 0; skip < 4; ++skip) {
          std::array<Vertex_index, 4> key{{no_vertex, no_vertex, no_vertex, no_vertex}};
          for(int k = 0, j = 0; k < 4; ++k)
            if(k != skip)
              key[std::size_t(j++)] = quad.key[std::size_t(k)];
          const std::size_t t = find_group(key);
          if(t != std::size_t(-1))
            found[c].emplace_back(g, t);
        }
      }
    }, true, 1);
    for(const auto& chunk : found)
      for(const auto& [g, t] : chunk) {
        const Face_record &quad = records_[group_begin_[g]], &triangle = records_[t];
        defects.add(Defect_kind::nonconforming_face, [&] {
          return describe(triangle) + " lies on half of " + describe(quad) + " (a triangle against a quadrilateral)";
        });
        handled_[group_begin_[g]] = 1;
        handled_[t] = 1;
      }
  }

  // What a group of records with one key is.
  enum class Verdict : std::uint8_t {
    interior,                // two cell faces, opposite: an interior face
    on_boundary,             // one cell face and a boundary face on it
    orphan,                  // boundary faces and no cell face
    open,                    // one cell face alone
    same_orientation,        // two cell faces running the same way
    different_quadrilaterals, // two cell faces, or a cell face and a boundary face, on the same four vertices
    crowded                  // more than two faces
  };

  Verdict verdict(std::size_t g) const
  {
    const std::size_t begin = group_begin_[g], end = group_begin_[g + 1];
    std::size_t number_of_cells = 0;
    while(begin + number_of_cells < end && !records_[begin + number_of_cells].is_boundary())
      ++number_of_cells;
    const std::size_t number_of_boundary = end - begin - number_of_cells;
    if(number_of_cells == 0)
      return Verdict::orphan;
    if(number_of_cells == 1 && number_of_boundary == 0)
      return Verdict::open;
    if(number_of_cells + number_of_boundary != 2)
      return Verdict::crowded;
    const Relative_orientation relative = compare(records_[begin], records_[begin + 1]);
    if(relative == Relative_orientation::different_polygon)
      return Verdict::different_quadrilaterals;
    if(number_of_cells == 2)
      return relative == Relative_orientation::opposite ? Verdict::interior : Verdict::same_orientation;
    return Verdict::on_boundary;
  }

  // Each group judged on its own, on all cores where TBB is; the faces and the defects taken in the
  // order of the groups.
  Face_adjacency match_groups(Defect_collector& defects, std::vector<std::string>& warnings)
  {
    Face_adjacency adjacency;
    adjacency.inward[0].assign(mesh_.boundary_triangles().size(), 0);
    adjacency.inward[1].assign(mesh_.boundary_quadrilaterals().size(), 0);

    struct Chunk
    {
      std::vector<Interior_face> interior;
      std::vector<Boundary_face_on_cell> boundary;
      std::vector<std::pair<std::size_t, Verdict>> defective; // (group, verdict)
      std::size_t number_inward = 0;
      std::size_t first_inward = std::size_t(-1); // its boundary record
    };
    const std::size_t groups = number_of_groups(), chunks = number_of_chunks(groups);
    std::vector<Chunk> found(chunks);
    for_each_index(0, chunks, [&](std::size_t c) {
      Chunk& out = found[c];
      for(std::size_t g = chunk_begin(groups, chunks, c); g < chunk_begin(groups, chunks, c + 1); ++g) {
        const std::size_t begin = group_begin_[g];
        if(handled_[begin])
          continue;
        const Verdict v = verdict(g);
        const Face_record &first = records_[begin], &second = records_[begin + 1 < records_.size() ? begin + 1 : begin];
        if(v == Verdict::interior) {
          out.interior.push_back(Interior_face{first.element, second.element, first.local_face, second.local_face});
        } else if(v == Verdict::on_boundary) {
          out.boundary.push_back(Boundary_face_on_cell{first.element, first.local_face, second.size, second.element});
          if(compare(first, second) == Relative_orientation::opposite) {
            adjacency.inward[second.size - 3][second.element] = 1; // each boundary face is in one group
            if(out.number_inward++ == 0)
              out.first_inward = begin + 1;
          }
        } else {
          out.defective.emplace_back(g, v);
        }
      }
    }, true, 1);

    std::size_t number_interior = 0, number_boundary = 0, number_inward = 0, first_inward = std::size_t(-1);
    for(const Chunk& chunk : found) {
      number_interior += chunk.interior.size();
      number_boundary += chunk.boundary.size();
      number_inward += chunk.number_inward;
      if(first_inward == std::size_t(-1))
        first_inward = chunk.first_inward;
    }
    adjacency.interior.reserve(number_interior);
    adjacency.boundary.reserve(number_boundary);
    for(Chunk& chunk : found) {
      adjacency.interior.insert(adjacency.interior.end(), chunk.interior.begin(), chunk.interior.end());
      adjacency.boundary.insert(adjacency.boundary.end(), chunk.boundary.begin(), chunk.boundary.end());
      std::vector<Interior_face>().swap(chunk.interior);
      for(const auto& [g, v] : chunk.defective)
        report(g, v, defects);
    }
    if(number_inward > 0)
      warnings.push_back(std::to_string(number_inward) +
                         " boundary faces are oriented into the domain (opposite to their cell's face), e.g. " +
                         describe(records_[first_inward]));
    return adjacency;
  }

  void report(std::size_t g, Verdict v, Defect_collector& defects) const
  {
    const std::size_t begin = group_begin_[g], end = group_begin_[g + 1];
    const Face_record& first = records_[begin];
    switch(v) {
    case Verdict::orphan:
      for(std::size_t i = begin; i < end; ++i)
        defects.add(Defect_kind::orphan_boundary_face,
                    [&] { return describe(records_[i]) + " is no face of any cell"; });
      return;
    case Verdict::open:
      defects.add(Defect_kind::open_face, [&] {
        return describe(first) + " is shared by no other cell and has no boundary face on it";
      });
      return;
    case Verdict::same_orientation:
      defects.add(Defect_kind::nonconforming_face, [&] {
        return describe(first) + " and " + describe(records_[begin + 1]) +
               " have the same orientation: both cells lie on the same side of the face";
      });
      return;
    case Verdict::different_quadrilaterals:
      defects.add(Defect_kind::nonconforming_face, [&] {
        const Face_record& second = records_[begin + 1];
        const std::string pair = second.is_boundary() ? describe(second) + " and " + describe(first)
                                                      : describe(first) + " and " + describe(second);
        return pair + " are different quadrilaterals on the same four vertices";
      });
      return;
    case Verdict::crowded:
      defects.add(Defect_kind::nonconforming_face, [&] {
        std::size_t number_of_cells = 0;
        while(begin + number_of_cells < end && !records_[begin + number_of_cells].is_boundary())
          ++number_of_cells;
        std::ostringstream out;
        out << describe(first) << " is shared by " << number_of_cells << " cell faces and "
            << (end - begin - number_of_cells)
            << " boundary faces (expected 2 cells, or 1 cell and 1 boundary face); another is "
            << describe(records_[begin + 1]);
        return out.str();
      });
      return;
    default:
      return;
    }
  }

  const Mesh& mesh_;
  const Element_status& status_;
  Cell_numbering numbering_;
  Face_records records_;
  Buffer<std::size_t> group_begin_;
  std::vector<std::size_t> bucket_begin_;
  std::vector<char> handled_; // by the first record of a group
};

/// Checks face conformity and returns the face adjacency.
template <class Mesh>
Face_adjacency check_face_conformity(const Mesh& mesh, const Element_status& status, Defect_collector& defects,
                                     std::vector<std::string>& warnings)
{
  Face_conformity_checker<Mesh> checker(mesh, status);
  return checker.run(defects, warnings);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_FACE_CONFORMITY_H
