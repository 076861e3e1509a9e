// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The advancing front: the oriented triangles between the part of the region
// already filled with tetrahedra and the part still empty. Every face points
// out of the empty part (the convention of the input front and of boundary
// faces). The front keeps three views of the same faces:
// - a hash from the vertex triple, to know at once whether a face of a new
//   tetrahedron closes a front face or would lie on the wrong side of one;
// - a dynamic octree of their boxes, for candidate vertices and crossing tests;
// - a priority queue, small and well-shaped faces first, postponed faces last.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FRONT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FRONT_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Open_hash_map.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Dynamic_box_octree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

using Local_vertex = std::uint32_t;
using Face_id = std::uint32_t;
constexpr Face_id no_face = Face_id(-1);

/// An oriented triangle of vertex ids, and its unoriented key.
struct Triangle_key
{
  std::array<Local_vertex, 3> sorted{};
  Triangle_key() = default;
  explicit Triangle_key(Local_vertex a, Local_vertex b, Local_vertex c)
  {
    if(a > b)
      std::swap(a, b);
    if(b > c)
      std::swap(b, c);
    if(a > b)
      std::swap(a, b);
    sorted = {{a, b, c}};
  }
  bool operator==(const Triangle_key& o) const { return sorted == o.sorted; }
};

inline std::uint64_t mix_bits(std::uint64_t h)
{
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

struct Triangle_key_hash
{
  std::uint64_t operator()(const Triangle_key& k) const
  {
    return mix_bits((std::uint64_t(k.sorted[0]) << 42) ^ (std::uint64_t(k.sorted[1]) << 21) ^ k.sorted[2] ^
                    (std::uint64_t(k.sorted[2]) << 50));
  }
};

struct Edge_key_hash
{
  std::uint64_t operator()(std::uint64_t k) const { return mix_bits(k); }
};

/// True iff (a,b,c) and (d,e,f) list the same vertices in the same cyclic order.
inline bool same_cyclic_order(const std::array<Local_vertex, 3>& t, Local_vertex a, Local_vertex b, Local_vertex c)
{
  return (t[0] == a && t[1] == b && t[2] == c) || (t[0] == b && t[1] == c && t[2] == a) ||
         (t[0] == c && t[1] == a && t[2] == b);
}

/// The angle (radians) of the empty wedge at edge (x, y) between the front face
/// (x, y, z) and a face through (y, x) whose third vertex is w, if it is below 120
/// degrees; 2 pi (a stand-in for "not sharp") otherwise. The empty side of a front
/// face is its negative one: the wedge is pi for a flat front, small for a sharp fold.
inline double sharp_wedge_angle(const Vector_3d& x, const Vector_3d& y, const Vector_3d& z, const Vector_3d& w)
{
  const double pi = CGAL_PI;
  Vector_3d e = y - x;
  const double el = e.length();
  if(!(el > 0))
    return 2 * pi;
  e = e * (1.0 / el);
  Vector_3d u = (z - x) - e * (z - x).dot(e), v = (w - x) - e * (w - x).dot(e);
  const double ul = u.length(), vl = v.length();
  if(!(ul > 0) || !(vl > 0))
    return 0;
  // Turning u forwards about e leads to the filled side of (x, y, z); the wedge is what
  // remains of the full turn from u to v. Below 120 degrees iff that turn ends past 240.
  const double sine = u.cross(v).dot(e) / (ul * vl), cosine = u.dot(v) / (ul * vl);
  if(sine == 0 && cosine > 0)
    return 0;
  if(!(sine < 0 && cosine > -0.5))
    return 2 * pi;
  return -std::atan2(sine, cosine);
}

template <class Point_3>
class Front
{
public:
  struct Face
  {
    std::array<Local_vertex, 3> v{};
    Box_3 box;
    double size = 0;         // edge length of the equilateral triangle of the same area
    double priority = 0;     // queue key among faces that failed as often
    std::uint32_t fails = 0; // times a tetrahedron could not be built on it
    std::uint32_t stamp = 0; // invalidates older queue entries
    bool alive = false;
    bool original = false; // a face of the input front
    bool urgent = false;   // makes a sharp fold with a neighbour: advanced first
  };

  /// Empty wedges below this angle (radians) make both faces urgent: the tetrahedron on
  /// both closes them well (a regular one has 70.5 degree dihedral angles), and a face
  /// of the wedge given another apex leaves a gap only poor tetrahedra can fill.
  static constexpr double sharp_fold = 80.0 * CGAL_PI / 180.0;

  explicit Front(const std::vector<Point_3>& points) : points_(points) {}

  void reset(const Box_3& domain)
  {
    faces_.clear();
    free_.clear();
    hash_.clear();
    edge_face_.clear();
    queue_ = Queue();
    octree_.reset(domain);
    alive_ = 0;
  }

  std::size_t size() const { return alive_; }
  bool empty() const { return alive_ == 0; }
  const Face& face(Face_id f) const { return faces_[f]; }
  std::size_t number_of_slots() const { return faces_.size(); }

  /// Adds the oriented face (a,b,c) and schedules it.
  Face_id add(Local_vertex a, Local_vertex b, Local_vertex c, bool original = false)
  {
    Face_id f;
    if(!free_.empty()) {
      f = free_.back();
      free_.pop_back();
    } else {
      f = Face_id(faces_.size());
      faces_.emplace_back();
    }
    Face& face = faces_[f];
    face.v = {{a, b, c}};
    face.box = Box_3::around({&points_[a], &points_[b], &points_[c]});
    const Vector_3d pa = Vector_3d::from_point(points_[a]), pb = Vector_3d::from_point(points_[b]), pc = Vector_3d::from_point(points_[c]);
    const double area = 0.5 * (pb - pa).cross(pc - pa).length();
    const double sum_squares = (pb - pa).squared_length() + (pc - pb).squared_length() + (pa - pc).squared_length();
    face.size = std::sqrt(area * 4.0 / std::sqrt(3.0));
    face.fails = 0;
    face.urgent = false;
    face.alive = true;
    face.original = original;
    ++face.stamp;
    // Well-shaped first among faces of one size: the shape factor is 1 for an equilateral face.
    const double shape = sum_squares > 0 ? 4.0 * std::sqrt(3.0) * area / sum_squares : 0.0;
    face.priority = face.size * (2.0 - shape);
    hash_.insert_or_assign(Triangle_key(a, b, c), f);
    octree_.insert(f, face.box);
    ++alive_;
    const Local_vertex v[3] = {a, b, c};
    for(int k = 0; k < 3; ++k)
      edge_face_.insert_or_assign(edge_key(v[k], v[(k + 1) % 3]), f);
    // A sharp fold of empty space is closed first, by the tetrahedron on both faces,
    // before either face gets a tetrahedron that leaves a sliver-thin gap.
    for(int k = 0; k < 3; ++k) {
      const Face_id g = across(f, k);
      if(g == no_face)
        continue;
      const auto& w = faces_[g].v;
      const Local_vertex x = v[k], y = v[(k + 1) % 3], z = v[(k + 2) % 3];
      const Local_vertex opposite = w[0] != x && w[0] != y ? w[0] : (w[1] != x && w[1] != y ? w[1] : w[2]);
      if(sharp_wedge_angle(Vector_3d::from_point(points_[x]), Vector_3d::from_point(points_[y]), Vector_3d::from_point(points_[z]),
                           Vector_3d::from_point(points_[opposite])) < sharp_fold) {
        face.urgent = true;
        if(!faces_[g].urgent) {
          faces_[g].urgent = true;
          ++faces_[g].stamp;
          push(g);
        }
      }
    }
    push(f);
    return f;
  }

  /// The live face through the edge k of `f` in the opposite direction, or `no_face`.
  Face_id across(Face_id f, int k) const
  {
    const auto& v = faces_[f].v;
    return edge_face_.find(edge_key(v[std::size_t((k + 1) % 3)], v[std::size_t(k)]));
  }

  void remove(Face_id f)
  {
    Face& face = faces_[f];
    hash_.erase(Triangle_key(face.v[0], face.v[1], face.v[2]));
    for(int k = 0; k < 3; ++k) {
      const std::uint64_t e = edge_key(face.v[std::size_t(k)], face.v[std::size_t((k + 1) % 3)]);
      if(edge_face_.find(e) == f)
        edge_face_.erase(e);
    }
    octree_.remove(f);
    face.alive = false;
    ++face.stamp;
    free_.push_back(f);
    --alive_;
  }

  /// The live face with the vertices (a,b,c) in this cyclic order, or `no_face`.
  Face_id find_oriented(Local_vertex a, Local_vertex b, Local_vertex c) const
  {
    const Face_id f = hash_.find(Triangle_key(a, b, c));
    if(f == no_face || !same_cyclic_order(faces_[f].v, a, b, c))
      return no_face;
    return f;
  }

  /// The live face on the vertices {a,b,c} in either orientation, or `no_face`.
  Face_id find_unoriented(Local_vertex a, Local_vertex b, Local_vertex c) const
  {
    return hash_.find(Triangle_key(a, b, c));
  }

  /// Puts `f` back in the queue after a failure: it comes after every face that failed fewer times.
  void postpone(Face_id f)
  {
    ++faces_[f].fails;
    ++faces_[f].stamp;
    push(f);
  }

  /// Queues a live face again with its failure count reset (after the front around it changed).
  void reschedule(Face_id f)
  {
    faces_[f].fails = 0;
    ++faces_[f].stamp;
    push(f);
  }

  /// The next live face to advance, or `no_face`.
  Face_id pop()
  {
    while(!queue_.empty()) {
      const Entry e = queue_.top();
      queue_.pop();
      if(faces_[e.face].alive && faces_[e.face].stamp == e.stamp)
        return e.face;
    }
    return no_face;
  }

  template <class F>
  void for_each_face_overlapping(const Box_3& box, F&& f) const
  {
    octree_.for_each_overlapping(box, f);
  }

  template <class F>
  void for_each_face(F&& f) const
  {
    for(Face_id i = 0; i < Face_id(faces_.size()); ++i)
      if(faces_[i].alive)
        f(i);
  }

private:
  static std::uint64_t edge_key(Local_vertex a, Local_vertex b) { return (std::uint64_t(a) << 32) | b; }

  struct Entry
  {
    std::uint32_t fails;
    bool urgent;
    double key;
    Face_id face;
    std::uint32_t stamp;
    // std::priority_queue keeps the largest on top: "larger" means later.
    bool operator<(const Entry& o) const
    {
      if(fails != o.fails)
        return fails > o.fails;
      if(urgent != o.urgent)
        return o.urgent;
      if(key != o.key)
        return key > o.key;
      return face > o.face;
    }
  };
  using Queue = std::priority_queue<Entry>;

  void push(Face_id f)
  {
    queue_.push(Entry{faces_[f].fails, faces_[f].urgent, faces_[f].priority, f, faces_[f].stamp});
  }

  const std::vector<Point_3>& points_;
  std::vector<Face> faces_;
  std::vector<Face_id> free_;
  Open_hash_map<Triangle_key, Face_id, Triangle_key_hash, no_face> hash_;
  Open_hash_map<std::uint64_t, Face_id, Edge_key_hash, no_face> edge_face_; // directed edge -> a face through it
  Queue queue_;
  Dynamic_box_octree octree_;
  std::size_t alive_ = 0;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FRONT_H
