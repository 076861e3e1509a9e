// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The advancing-front fill, step by step:
//   check the front -> sizing field -> front loop -> closure (pocket fills,
//   retreats, front loop again) -> optimisation -> write the tetrahedra.
// Each step lives in its own file next to this one.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_ADVANCING_FRONT_MESHER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_ADVANCING_FRONT_MESHER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Fill_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Candidate_selection.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Candidate_validation.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Fill_state.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Front_checks.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Mesh_optimization.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Pocket_fill.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Retreat.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class GT, class Visitor>
class Advancing_front_mesher
{
public:
  using Mesh = Hybrid_mesh_3<GT>;
  using Point_3 = typename GT::Point_3;
  using Input_face = std::array<Vertex_index, 3>;
  using Selection = Candidate_selection<GT>;
  using Candidate = typename Selection::Candidate;

  Advancing_front_mesher(Mesh& mesh, const std::vector<Input_face>& front, const Fill_settings& settings,
                         std::function<double(const Point_3&)> user_sizing, Visitor& visitor)
    : mesh_(mesh), input_(front), user_sizing_(std::move(user_sizing)), visitor_(visitor)
  {
    s_.settings = settings;
  }

  Fill_report run()
  {
    const auto start = Clock::now();
    phase("input checks", s_.report.seconds_input_checks, [&] { check_input(); });
    phase("sizing", s_.report.seconds_sizing, [&] { build_sizing_field(); });
    phase("advancing front", s_.report.seconds_advancing_front, [&] {
      start_front();
      advance(0);
    });
    phase("closure", s_.report.seconds_closure, [&] { close_front(); });
    phase("optimization", s_.report.seconds_optimization, [&] { optimize(); });
    write_to_mesh();
    s_.report.seconds_total = seconds_since(start);
    return s_.report;
  }

private:
  using Clock = std::chrono::steady_clock;

  static double seconds_since(Clock::time_point t)
  {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }

  template <class F>
  void phase(const char* name, double& seconds, F&& f)
  {
    visitor_.on_phase_begin(name);
    const auto t = Clock::now();
    f();
    seconds = seconds_since(t);
    visitor_.on_phase_end(name, seconds);
  }

  // ---- 1. the front must bound a region --------------------------------------
  void check_input()
  {
    checked_ = Front_checks<GT>::check(mesh_.points(), input_);
    s_.points = checked_.points;
    s_.number_of_front_vertices = s_.points.size();
    s_.report.number_of_front_faces = input_.size();
    s_.report.number_of_front_vertices = s_.points.size();
    s_.report.number_of_shells = checked_.number_of_shells;
    s_.report.region_volume = checked_.volume;
  }

  // ---- 2. target sizes, graded from the front ---------------------------------
  void build_sizing_field()
  {
    std::vector<double> length_sum(s_.points.size(), 0.0);
    std::vector<int> edges(s_.points.size(), 0);
    for(const auto& f : checked_.faces)
      for(int k = 0; k < 3; ++k) {
        // Each edge appears in two faces; counting it from both sides keeps the mean unbiased.
        const Local_vertex u = f[std::size_t(k)], v = f[std::size_t((k + 1) % 3)];
        const double l = (Vector_3d::from_point(s_.points[u]) - Vector_3d::from_point(s_.points[v])).length();
        length_sum[u] += l;
        length_sum[v] += l;
        edges[u] += 1;
        edges[v] += 1;
      }
    std::vector<Vector_3d> positions;
    std::vector<double> sizes;
    for(std::size_t v = 0; v < s_.points.size(); ++v) {
      positions.push_back(Vector_3d::from_point(s_.points[v]));
      sizes.push_back(length_sum[v] / edges[v]);
    }
    s_.sizing.build(positions, sizes, s_.settings.growth_rate, user_sizing_);
    s_.target_size.clear();
    for(const Point_3& p : s_.points)
      s_.target_size.push_back(s_.sizing(p));
  }

  // ---- 3. the front loop ------------------------------------------------------
  void start_front()
  {
    Box_3 domain = Box_3::around({&s_.points[0]});
    for(const Point_3& p : s_.points)
      domain.extend(Box_3::around({&p}));
    s_.front.reset(domain);
    for(const auto& f : checked_.faces)
      s_.front.add(f[0], f[1], f[2], true);
    s_.tetrahedra.reserve_vertices(s_.points.size());
  }

  // Advances the front until every face is closed or has failed too often.
  // `round` > 0 after a retreat: the ideal height varies so the loop does not
  // rebuild the configuration that got stuck.
  void advance(int round)
  {
    static const double height_factors[] = {1.0, 0.85, 1.15, 0.7, 1.3, 0.6};
    const double height_factor = height_factors[round % 6];
    Selection selection(s_);
    Nearby_faces nearby;
    std::vector<Candidate> candidates;
    std::size_t since_progress = 0;
    for(Face_id f = s_.front.pop(); f != no_face; f = s_.front.pop()) {
      const int attempt = int(s_.front.face(f).fails);
      if(attempt >= int(s_.settings.quality_floor.size()))
        continue; // set aside: left for the closure
      if(!advance_face(f, attempt, height_factor, selection, nearby, candidates)) {
        s_.front.postpone(f);
        ++s_.report.number_of_postponements;
      }
      if(++since_progress == 4096) {
        since_progress = 0;
        visitor_.on_progress(s_.tetrahedra.size(), s_.front.size());
      }
    }
  }

  // Builds the best valid tetrahedron on `f`, if any.
  bool advance_face(Face_id f, int attempt, double height_factor, Selection& selection, Nearby_faces& nearby,
                    std::vector<Candidate>& candidates)
  {
    selection.collect(f, attempt, height_factor, nearby, candidates);
    // The last attempt tries every candidate: rare, and it saves a retreat.
    const std::size_t max_tries = attempt + 1 < int(s_.settings.quality_floor.size()) ? 12 + 8 * std::size_t(attempt) : std::size_t(-1);
    for(std::size_t i = 0; i < candidates.size() && i < max_tries; ++i) {
      const Candidate c = candidates[i];
      const Local_vertex apex = c.is_new ? Local_vertex(s_.points.size()) : c.vertex;
      const Point_3& apex_point = c.is_new ? c.point : s_.points[c.vertex];
      // A candidate that closes a sharp fold is exempt: the fold's angle is already there,
      // and every other apex would leave it thinner still.
      if(s_.settings.dihedral_floor[std::size_t(attempt)] > 0 && !c.closes_sharp_fold) {
        const auto& w = s_.front.face(f).v;
        const double least = least_dihedral_angle(Vector_3d::from_point(s_.points[w[0]]), Vector_3d::from_point(s_.points[w[2]]),
                                                  Vector_3d::from_point(s_.points[w[1]]), Vector_3d::from_point(apex_point));
        if(least < s_.settings.dihedral_floor[std::size_t(attempt)]) {
          continue;
        }
      }
      Face_id blocker;
      if(Candidate_validation<GT>::is_valid(s_, f, apex, apex_point, nearby, blocker)) {
        const auto v = s_.front.face(f).v;
        const Local_vertex chosen = c.is_new ? s_.add_vertex(c.point) : c.vertex;
        s_.add_tetrahedron({{v[0], v[2], v[1], chosen}});
        return true;
      }
      if(blocker != no_face)
        selection.add_blocker_vertices(f, blocker, attempt, candidates);
    }
    return false;
  }

  // ---- 4. closure: pockets, retreats, advance again -------------------------
  void close_front()
  {
    for(int round = 1;; ++round) {
      if(s_.front.empty())
        return;
      fill_pockets(true);
      fill_pockets(false);
      for(const auto& pocket : front_components(s_, false))
        if(pocket.size() <= 600 && fill_pocket_exhaustively(s_, pocket, 4 * pocket.size() + 50)) {
          ++s_.report.number_of_pocket_fills;
          visitor_.on_pocket_filled(pocket.size());
        }
      if(s_.front.empty())
        return;
      if(round > s_.settings.max_retreat_rounds)
        throw_cannot_close();
      std::vector<Face_id> stuck;
      s_.front.for_each_face([&](Face_id f) { stuck.push_back(f); });
      const std::size_t deleted = retreat_around(s_, stuck, round);
      ++s_.report.number_of_retreats;
      s_.report.number_of_deleted_tetrahedra += deleted;
      visitor_.on_retreat(std::size_t(round), stuck.size(), deleted);
      // Every other round, the enlarged hole is first offered to the star-point fill: it
      // is rounder than the pocket it grew from, and the front loop, run again on it,
      // tends to rebuild the same pocket.
      if(round % 2 == 1) {
        fill_pockets(true);
        fill_pockets(false);
      }
      s_.front.for_each_face([&](Face_id f) {
        if(s_.front.face(f).fails > 0)
          s_.front.reschedule(f);
      });
      advance(round);
    }
  }

  // Star-point fills of the pockets left (see Pocket_fill.h).
  void fill_pockets(bool through_manifold_edges_only)
  {
    for(const auto& pocket : front_components(s_, through_manifold_edges_only))
      if(fill_pocket_from_star_point(s_, pocket)) {
        ++s_.report.number_of_pocket_fills;
        visitor_.on_pocket_filled(pocket.size());
      }
  }

  [[noreturn]] void throw_cannot_close()
  {
    std::vector<Face_id> left;
    s_.front.for_each_face([&](Face_id f) { left.push_back(f); });
    const auto& v = s_.front.face(left.front()).v;
    const Vector_3d c = (Vector_3d::from_point(s_.points[v[0]]) + Vector_3d::from_point(s_.points[v[1]]) + Vector_3d::from_point(s_.points[v[2]])) *
                      (1.0 / 3.0);
    std::ostringstream m;
    m << "fill_with_tetrahedra: could not close the front after " << s_.settings.max_retreat_rounds
      << " retreat rounds (option max_retreat_rounds): " << left.size() << " faces remain, the first near (" << c.x
      << ", " << c.y << ", " << c.z << ")";
    throw Meshing_error(m.str());
  }

  // ---- 5. optimisation, input vertices fixed ----------------------------------
  void optimize()
  {
    Mesh_optimization<GT> optimization(s_);
    optimization.run(s_.settings.optimization_passes);
  }

  // ---- 6. output --------------------------------------------------------------
  void write_to_mesh()
  {
    std::vector<Vertex_index> index(s_.points.size(), Vertex_index(-1));
    for(std::size_t v = 0; v < s_.number_of_front_vertices; ++v)
      index[v] = checked_.mesh_vertex[v];
    std::vector<char> used(s_.points.size(), 0);
    for(Tetrahedron_id t = 0; t < s_.tetrahedra.number_of_slots(); ++t)
      if(s_.tetrahedra[t].alive)
        for(Local_vertex u : s_.tetrahedra[t].v)
          used[u] = 1;
    for(std::size_t v = s_.number_of_front_vertices; v < s_.points.size(); ++v)
      if(used[v]) {
        index[v] = mesh_.add_vertex(s_.points[v]);
        ++s_.report.number_of_interior_vertices;
      }
    Fill_report& r = s_.report;
    r.minimum_dihedral_angle = 180;
    r.maximum_dihedral_angle = 0;
    double angle_sum = 0;
    for(Tetrahedron_id t = 0; t < s_.tetrahedra.number_of_slots(); ++t) {
      if(!s_.tetrahedra[t].alive)
        continue;
      const auto& v = s_.tetrahedra[t].v;
      mesh_.add_tetrahedron(index[v[0]], index[v[1]], index[v[2]], index[v[3]], Cell_region::interior);
      const Vector_3d p0 = Vector_3d::from_point(s_.points[v[0]]), p1 = Vector_3d::from_point(s_.points[v[1]]),
                    p2 = Vector_3d::from_point(s_.points[v[2]]), p3 = Vector_3d::from_point(s_.points[v[3]]);
      r.meshed_volume += (p1 - p0).dot((p2 - p0).cross(p3 - p0)) / 6.0;
      for(double a : dihedral_angles(p0, p1, p2, p3)) {
        r.minimum_dihedral_angle = (std::min)(r.minimum_dihedral_angle, a);
        r.maximum_dihedral_angle = (std::max)(r.maximum_dihedral_angle, a);
        angle_sum += a;
        ++r.dihedral_angle_histogram[(std::min)(std::size_t(a / 10.0), std::size_t(17))];
      }
      ++r.number_of_tetrahedra;
    }
    r.mean_dihedral_angle = r.number_of_tetrahedra > 0 ? angle_sum / (6.0 * double(r.number_of_tetrahedra)) : 0;
    if(r.number_of_tetrahedra == 0)
      r.minimum_dihedral_angle = 0;
  }

  Mesh& mesh_;
  const std::vector<Input_face>& input_;
  std::function<double(const Point_3&)> user_sizing_;
  Visitor& visitor_;
  Checked_front<Point_3> checked_;
  Fill_state<GT> s_;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_ADVANCING_FRONT_MESHER_H
