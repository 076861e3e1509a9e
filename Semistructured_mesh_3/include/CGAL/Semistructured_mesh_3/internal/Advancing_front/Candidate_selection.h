// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The apexes worth trying on a front face, best first.
//
// The ideal point sits above the face centroid on the inward normal, at the
// height that gives edges of the target length L (the sizing field at that
// point, kept within a factor of the face's own size so a tetrahedron never
// jumps sizes). The other candidates are the front vertices near it on the
// empty side of the face. A candidate is scored by the mean ratio of the
// tetrahedron it makes; an existing vertex is preferred to a new point of
// comparable quality (fewer points, and no thin gap left between a new point
// and a front vertex next to it). A new point too close to the front is not
// offered: the gap it would leave could only be closed by poor tetrahedra.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_CANDIDATE_SELECTION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_CANDIDATE_SELECTION_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Candidate_validation.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class GT>
class Candidate_selection
{
public:
  using Point_3 = typename GT::Point_3;

  struct Candidate
  {
    Local_vertex vertex = 0; // for an existing vertex
    Point_3 point;           // for a new one
    bool is_new = false;
    double quality = 0; // mean ratio of the tetrahedron
    double score = 0;
    // Closes a sharp fold of empty space with the face across an edge: tried first and
    // exempt from the quality floors, since any other way of filling the fold is worse.
    bool closes_sharp_fold = false;
  };

  /// The weight of a new point against an existing vertex.
  static constexpr double new_point_weight = 0.72;
  /// The relative score bonus for each front face (besides the base) a candidate closes.
  static constexpr double closing_bonus = 0.25;

  explicit Candidate_selection(const Fill_state<GT>& s) : s_(s) {}

  /// Fills `nearby` with the front faces that may meet any candidate tetrahedron on `f`
  /// and `candidates` with the candidates, best first. `attempt` counts the face's
  /// failures (wider search, lower standards); `height_factor` scales the ideal height.
  void collect(Face_id f, int attempt, double height_factor, Nearby_faces& nearby,
               std::vector<Candidate>& candidates)
  {
    nearby.faces.clear();
    candidates.clear();
    const auto& face = s_.front.face(f);
    const Point_3 &pa = s_.points[face.v[0]], &pb = s_.points[face.v[1]], &pc = s_.points[face.v[2]];
    a_ = Vector_3d::from_point(pa);
    b_ = Vector_3d::from_point(pb);
    c_ = Vector_3d::from_point(pc);
    const Vector_3d normal = (b_ - a_).cross(c_ - a_);
    const double normal_length = normal.length();
    if(!(normal_length > 0))
      return;
    const Vector_3d inward = normal * (-1.0 / normal_length);
    const Vector_3d centroid = (a_ + b_ + c_) * (1.0 / 3.0);
    const double face_size = face.size;
    const double spread = ((a_ - centroid).squared_length() + (b_ - centroid).squared_length() +
                           (c_ - centroid).squared_length()) / 3.0;

    // Target length: the field a little inside the face, within [0.7, 1.5] face sizes.
    const Vector_3d probe = centroid + inward * (0.8 * face_size);
    double bound = std::numeric_limits<double>::infinity();
    for(Local_vertex u : face.v)
      bound = (std::min)(bound, s_.target_size[u] + s_.sizing.slope() * (probe - Vector_3d::from_point(s_.points[u])).length());
    const double field = s_.sizing.estimate(Point_3(probe.x, probe.y, probe.z), bound);
    const double length = (std::max)(0.7 * face_size, (std::min)(1.5 * face_size, field));
    const double height =
      height_factor * std::sqrt((std::max)(length * length - spread, 0.2 * length * length));
    ideal_ = centroid + inward * height;
    // Long thin faces (spikes, stretched prism tops) reach further than their area says.
    const double longest_edge =
      std::sqrt((std::max)({(b_ - a_).squared_length(), (c_ - b_).squared_length(), (a_ - c_).squared_length()}));
    const double radius =
      s_.settings.search_radius[std::size_t(attempt)] * (std::max)(length, (attempt >= 2 ? 1.0 : 0.5) * longest_edge);

    Box_3 query = face.box;
    Box_3 ball;
    ball.min = {{ideal_.x - radius, ideal_.y - radius, ideal_.z - radius}};
    ball.max = {{ideal_.x + radius, ideal_.y + radius, ideal_.z + radius}};
    query.extend(ball);
    nearby.box = query;
    nearby.gathered = true;
    // The octree's order depends only on the history of insertions and removals: deterministic.
    s_.front.for_each_face_overlapping(query, [&](Face_id g) { nearby.faces.push_back(g); });
    find_neighbours(f);
    attempt_ = attempt;

    // Existing vertices.
    ++stamp_;
    if(mark_.size() < s_.points.size())
      mark_.resize(s_.points.size(), 0);
    mark_[face.v[0]] = mark_[face.v[1]] = mark_[face.v[2]] = stamp_;
    // Within the search radius; and at any distance, the apexes of the faces across the
    // edges (closing a sharp fold) and, after a failure, every vertex of a face touching this one.
    for(int k = 0; k < 3; ++k) {
      const Local_vertex u = neighbour_[k];
      if(u != Local_vertex(-1) && mark_[u] != stamp_) {
        mark_[u] = stamp_;
        add_existing(u, pa, pb, pc, Vector_3d::from_point(s_.points[u]), candidates);
      }
    }
    for(Face_id g : nearby.faces) {
      const auto& w = s_.front.face(g).v;
      const bool touching = attempt >= 1 && (w[0] == face.v[0] || w[0] == face.v[1] || w[0] == face.v[2] ||
                                             w[1] == face.v[0] || w[1] == face.v[1] || w[1] == face.v[2] ||
                                             w[2] == face.v[0] || w[2] == face.v[1] || w[2] == face.v[2]);
      for(Local_vertex u : w) {
        if(mark_[u] == stamp_)
          continue;
        const Vector_3d q = Vector_3d::from_point(s_.points[u]);
        if(!touching && (q - ideal_).length() > radius)
          continue;
        mark_[u] = stamp_;
        add_existing(u, pa, pb, pc, q, candidates);
      }
    }

    // New points: the ideal one, lower ones after failures. A new point keeps a free zone
    // of a fraction of the target size from every front face. It is measured in the field,
    // never in the face: small faces get closed by existing vertices instead of seeding
    // ever smaller tetrahedra, and the number of points stays bounded (they are at least
    // that far apart), so the loop terminates.
    static const double free_fraction[4] = {0.45, 0.3, 0.15, 0.08};
    const double free_distance = free_fraction[attempt] * field;
    const double heights[6] = {1.0, 0.6, 0.35, 0.2, 0.1, 0.05};
    const int number_of_heights = attempt == 0 ? 1 : attempt < 3 ? 3 : 6;
    for(int i = 0; i < number_of_heights; ++i) {
      const Vector_3d p = centroid + inward * (height * heights[i]);
      bool free = true;
      for(Face_id g : nearby.faces) {
        if(g == f)
          continue;
        const auto& other = s_.front.face(g);
        if(box_distance_exceeds(other.box, p, free_distance))
          continue;
        if(distance_to_triangle(p, Vector_3d::from_point(s_.points[other.v[0]]), Vector_3d::from_point(s_.points[other.v[1]]),
                                Vector_3d::from_point(s_.points[other.v[2]])) < free_distance) {
          free = false;
          break;
        }
      }
      for(int k = 0; k < 3 && free; ++k)
        free = (p - (k == 0 ? a_ : k == 1 ? b_ : c_)).length() >= free_distance;
      if(!free)
        continue;
      const double fold = fold_factor(Local_vertex(-1), p);
      if(!(fold > 0))
        continue;
      Candidate c;
      c.is_new = true;
      c.point = Point_3(p.x, p.y, p.z);
      c.quality = mean_ratio(a_, c_, b_, p);
      c.score = new_point_weight * c.quality * fold;
      candidates.push_back(c);
    }
    const double floor = s_.settings.quality_floor[std::size_t(attempt)];
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [floor](const Candidate& c) {
                                      return !(c.quality > (c.closes_sharp_fold ? numerically_flat_quality : floor));
                                    }),
                     candidates.end());
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  }

  /// Adds the vertices of `blocker` (a front face that stopped a candidate) as candidates,
  /// after the ones already listed: they are often the apex that does fit.
  void add_blocker_vertices(Face_id f, Face_id blocker, int attempt, std::vector<Candidate>& candidates)
  {
    const auto& face = s_.front.face(f);
    const Point_3 &pa = s_.points[face.v[0]], &pb = s_.points[face.v[1]], &pc = s_.points[face.v[2]];
    const double floor = s_.settings.quality_floor[std::size_t(attempt)];
    for(Local_vertex u : s_.front.face(blocker).v) {
      if(u < mark_.size() && mark_[u] == stamp_)
        continue;
      if(mark_.size() <= u)
        mark_.resize(std::size_t(u) + 1, 0);
      mark_[u] = stamp_;
      const std::size_t before = candidates.size();
      add_existing(u, pa, pb, pc, Vector_3d::from_point(s_.points[u]), candidates);
      if(candidates.size() > before &&
         !(candidates.back().quality > (candidates.back().closes_sharp_fold ? numerically_flat_quality : floor)))
        candidates.pop_back();
    }
  }

  const Vector_3d& ideal_point() const { return ideal_; }

private:
  void add_existing(Local_vertex u, const Point_3& pa, const Point_3& pb, const Point_3& pc, const Vector_3d& q,
                    std::vector<Candidate>& candidates) const
  {
    if(CGAL::orientation(pa, pb, pc, s_.points[u]) != CGAL::NEGATIVE)
      return;
    const double fold = fold_factor(u, q);
    if(!(fold > 0))
      return;
    Candidate c;
    c.vertex = u;
    c.quality = mean_ratio(a_, c_, b_, q);
    // Closing front faces besides the base shrinks the front: a bonus per face closed,
    // in proportion to the quality (a sliver earns nothing by closing faces).
    // The faces (a,c,u), (c,b,u), (a,u,b) it closes are the faces across the base's edges.
    const int closes = int(neighbour_[0] == u) + int(neighbour_[1] == u) + int(neighbour_[2] == u);
    c.score = c.quality * fold * (1.0 + closing_bonus * closes);
    for(int k = 0; k < 3; ++k)
      if(sharp_neighbour_[k] == u)
        c.closes_sharp_fold = true;
    if(c.closes_sharp_fold)
      c.score += 2.0;
    candidates.push_back(c);
  }

  // The front face across each edge of the face: for edge k = (x, y), the third vertex
  // of the face that runs through it as (y, x), and what the fold test needs of it.
  void find_neighbours(Face_id f)
  {
    const auto& v = s_.front.face(f).v;
    const Vector_3d* corner[3] = {&a_, &b_, &c_};
    for(int k = 0; k < 3; ++k) {
      neighbour_[k] = Local_vertex(-1);
      sharp_neighbour_[k] = Local_vertex(-1);
      const Vector_3d &x = *corner[k], &y = *corner[(k + 1) % 3];
      edge_origin_[k] = x;
      edge_direction_[k] = y - x;
      const double l = edge_direction_[k].length();
      if(!(l > 0))
        continue;
      edge_direction_[k] = edge_direction_[k] * (1.0 / l);
      const Face_id g = s_.front.across(f, k);
      if(g == no_face)
        continue;
      for(Local_vertex d : s_.front.face(g).v)
        if(d != v[std::size_t(k)] && d != v[std::size_t((k + 1) % 3)]) {
          const Vector_3d q = Vector_3d::from_point(s_.points[d]);
          Vector_3d w = (q - x) - edge_direction_[k] * (q - x).dot(edge_direction_[k]);
          const double wl = w.length();
          if(!(wl > 0))
            continue;
          neighbour_[k] = d;
          neighbour_direction_[k] = w * (1.0 / wl);
          if(sharp_wedge_angle(x, y, *corner[(k + 2) % 3], q) < Front<Point_3>::sharp_fold)
            sharp_neighbour_[k] = d;
        }
    }
  }

  // A tetrahedron whose new face makes a thin wedge of empty space with the front face
  // across the same edge leaves a gap only slivers can fill (the "fold angle" of Ani3D).
  // Returns a factor in (0, 1] for the score (1 from 30 degrees up), or 0 to reject.
  double fold_factor(Local_vertex apex, const Vector_3d& p) const
  {
    const double pi = CGAL_PI;
    static const double reject_below[4] = {12, 6, 0, 0}; // degrees, by attempt
    double smallest = 2 * pi;
    for(int k = 0; k < 3; ++k) {
      if(neighbour_[k] == Local_vertex(-1) || neighbour_[k] == apex) // none, or that face gets closed
        continue;
      const Vector_3d& e = edge_direction_[k];
      Vector_3d u = (p - edge_origin_[k]) - e * (p - edge_origin_[k]).dot(e);
      const double ul = u.length();
      if(!(ul > 0))
        return 0;
      u = u * (1.0 / ul);
      // The empty side of the new face (x, y, p) is reached by turning u backwards about
      // e; the wedge is under 30 degrees iff the forward turn to the neighbour ends past 330.
      const double sine = u.cross(neighbour_direction_[k]).dot(e), cosine = u.dot(neighbour_direction_[k]);
      if(sine == 0 && cosine > 0)
        return attempt_ < 2 ? 0 : 0.25;
      if(sine < 0 && cosine > 0.8660254037844386)
        smallest = (std::min)(smallest, -std::atan2(sine, cosine));
    }
    const double degrees = smallest * 180.0 / pi;
    if(degrees < reject_below[attempt_])
      return 0;
    return (std::min)(1.0, 0.25 + degrees / 40.0);
  }

  static bool box_distance_exceeds(const Box_3& b, const Vector_3d& p, double d)
  {
    const double c[3] = {p.x, p.y, p.z};
    double d2 = 0;
    for(int i = 0; i < 3; ++i) {
      const double g = c[i] < b.min[i] ? b.min[i] - c[i] : (c[i] > b.max[i] ? c[i] - b.max[i] : 0.0);
      d2 += g * g;
    }
    return d2 > d * d;
  }

  // Distance from p to the triangle abc (doubles; a heuristic, never a validity decision).
  static double distance_to_triangle(const Vector_3d& p, const Vector_3d& a, const Vector_3d& b, const Vector_3d& c)
  {
    const Vector_3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if(d1 <= 0 && d2 <= 0)
      return ap.length();
    const Vector_3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if(d3 >= 0 && d4 <= d3)
      return bp.length();
    const double vc = d1 * d4 - d3 * d2;
    if(vc <= 0 && d1 >= 0 && d3 <= 0)
      return (p - (a + ab * (d1 / (d1 - d3)))).length();
    const Vector_3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if(d6 >= 0 && d5 <= d6)
      return cp.length();
    const double vb = d5 * d2 - d1 * d6;
    if(vb <= 0 && d2 >= 0 && d6 <= 0)
      return (p - (a + ac * (d2 / (d2 - d6)))).length();
    const double va = d3 * d6 - d5 * d4;
    if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
      return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).length();
    const double denominator = 1.0 / (va + vb + vc);
    const Vector_3d closest = a + ab * (vb * denominator) + ac * (vc * denominator);
    return (p - closest).length();
  }

  const Fill_state<GT>& s_;
  Vector_3d a_, b_, c_, ideal_;
  int attempt_ = 0;
  Local_vertex neighbour_[3] = {Local_vertex(-1), Local_vertex(-1), Local_vertex(-1)};
  Local_vertex sharp_neighbour_[3] = {Local_vertex(-1), Local_vertex(-1), Local_vertex(-1)};
  Vector_3d edge_origin_[3], edge_direction_[3], neighbour_direction_[3];
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_CANDIDATE_SELECTION_H
