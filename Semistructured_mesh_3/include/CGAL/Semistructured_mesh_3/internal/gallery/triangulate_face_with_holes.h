// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A face bounded by closed loops of existing vertices (an outer boundary and
// holes, e.g. the floor around a cylinder's footprint), triangulated in a 2D
// parameter plane by a constrained Delaunay triangulation. The loops' vertices
// are the ones the neighbouring patches already use, so the face conforms to
// them; inside, a grid of Steiner points keeps the triangles small (a fine
// reference surface on a curved face, reasonable shapes on a planar one).
// Inside/outside is decided by the triangulation (nesting of constraints),
// exactly.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TRIANGULATE_FACE_WITH_HOLES_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TRIANGULATE_FACE_WITH_HOLES_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/mark_nesting_levels.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// A vertex of a face boundary: its index in the builder and its position in
/// the face's parameter plane.
struct Loop_vertex
{
  std::size_t vertex;
  double u, v;
};

/// A closed loop (the last vertex connects to the first).
using Loop = std::vector<Loop_vertex>;

struct Cdt_face_info
{
  int nesting_level = -1;
  bool in_domain() const { return nesting_level % 2 == 1; }
};

template <class GeomTraits>
struct Face_cdt
{
  using Vb = Triangulation_vertex_base_with_info_2<std::size_t, GeomTraits>;
  using Fbb = Triangulation_face_base_with_info_2<Cdt_face_info, GeomTraits>;
  using Fb = Constrained_triangulation_face_base_2<GeomTraits, Fbb>;
  using Tds = Triangulation_data_structure_2<Vb, Fb>;
  // Constraints never cross in a valid face; if they do, refuse rather than
  // construct an intersection point.
  using Tag = No_constraint_intersection_requiring_constructions_tag;
  using Type = Constrained_Delaunay_triangulation_2<GeomTraits, Tds, Tag>;
};

/// Marks the faces of `cdt` with their nesting level: 0 outside, 1 inside the
/// outer loop, 2 in a hole, ...
template <class Cdt>
void mark_nesting_levels(Cdt& cdt)
{
  internal::mark_nesting_levels(cdt, [](auto f) -> int& { return f->info().nesting_level; });
}

/// A Steiner point offered to a face: kept if it lies inside the face and at
/// least `clearance` away from every boundary segment (so no sliver is made
/// against a boundary segment no longer than about twice the clearance).
struct Steiner_candidate
{
  double u, v, clearance;
};

/// Candidates on a grid of step about `spacing` over the bounding box of `loops`.
inline std::vector<Steiner_candidate> steiner_grid(const std::vector<Loop>& loops, double spacing)
{
  std::vector<Steiner_candidate> candidates;
  if(spacing <= 0)
    return candidates;
  double umin = std::numeric_limits<double>::max(), vmin = umin, umax = -umin, vmax = -umin;
  for(const Loop& loop : loops)
    for(const Loop_vertex& lv : loop) {
      umin = std::min(umin, lv.u), umax = std::max(umax, lv.u);
      vmin = std::min(vmin, lv.v), vmax = std::max(vmax, lv.v);
    }
  const int nu = std::max(1, int(std::floor((umax - umin) / spacing)));
  const int nv = std::max(1, int(std::floor((vmax - vmin) / spacing)));
  const double step_u = (umax - umin) / nu, step_v = (vmax - vmin) / nv;
  const double clearance = 0.5 * std::min(step_u, step_v);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
      candidates.push_back({umin + (i + 0.5) * step_u, vmin + (j + 0.5) * step_v, clearance});
  return candidates;
}

/// Triangulates the face bounded by `loops` (outer boundary and holes, in any
/// order and orientation) into `builder` on patch `patch`, with the Steiner
/// points of `candidates` that pass their test; `map(u, v)` places a Steiner
/// point of the parameter plane on the surface. Triangles are
/// counterclockwise in the parameter plane, or clockwise with `reverse`.
template <class GeomTraits, class Map>
void add_face_with_holes(Surface_builder<GeomTraits>& builder, const std::vector<Loop>& loops, const Map& map,
                         const std::vector<Steiner_candidate>& candidates, bool reverse, Patch_id patch,
                         const std::string& face_name)
{
  using Cdt = typename Face_cdt<GeomTraits>::Type;
  using Point_2 = typename GeomTraits::Point_2;
  const std::string where = "gallery case " + builder.case_name() + ", face " + face_name;

  Cdt cdt;
  try {
    for(const Loop& loop : loops) {
      std::vector<typename Cdt::Vertex_handle> handles;
      for(const Loop_vertex& lv : loop) {
        const std::size_t before = cdt.number_of_vertices();
        const auto vh = cdt.insert(Point_2(lv.u, lv.v));
        if(cdt.number_of_vertices() == before && vh->info() != lv.vertex)
          throw Error(where + ": two boundary vertices at the same parameter point (internal error)");
        vh->info() = lv.vertex;
        handles.push_back(vh);
      }
      for(std::size_t i = 0; i < handles.size(); ++i)
        cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
    }
  } catch(const typename Cdt::Intersection_of_constraints_exception&) {
    throw Error(where + ": its boundary loops cross (internal error)");
  }
  mark_nesting_levels(cdt);

  if(!candidates.empty()) {
    // Boundary segments bucketed, to find the ones near a candidate quickly
    // (a spacing choice, not a validity decision: which points are inside
    // the face is decided by the triangulation).
    struct Segment
    {
      double au, av, bu, bv;
    };
    std::vector<Segment> segments;
    double umin = std::numeric_limits<double>::max(), vmin = umin, umax = -umin, vmax = -umin, reach = 0;
    for(const Loop& loop : loops)
      for(std::size_t i = 0; i < loop.size(); ++i) {
        const Loop_vertex& a = loop[i];
        const Loop_vertex& b = loop[(i + 1) % loop.size()];
        segments.push_back({a.u, a.v, b.u, b.v});
        umin = std::min(umin, a.u), umax = std::max(umax, a.u);
        vmin = std::min(vmin, a.v), vmax = std::max(vmax, a.v);
      }
    for(const Steiner_candidate& c : candidates)
      reach = std::max(reach, c.clearance);
    const double bucket = std::max({2 * reach, (umax - umin) / 512, (vmax - vmin) / 512, 1e-300});
    const int nu = int((umax - umin) / bucket) + 1, nv = int((vmax - vmin) / bucket) + 1;
    std::vector<std::vector<std::size_t>> buckets(std::size_t(nu) * nv);
    auto bucket_index = [&](double u, double w) {
      return std::make_pair(std::clamp(int(std::floor((u - umin) / bucket)), 0, nu - 1),
                            std::clamp(int(std::floor((w - vmin) / bucket)), 0, nv - 1));
    };
    for(std::size_t s = 0; s < segments.size(); ++s) {
      const Segment& g = segments[s];
      const auto lo = bucket_index(std::min(g.au, g.bu) - reach, std::min(g.av, g.bv) - reach);
      const auto hi = bucket_index(std::max(g.au, g.bu) + reach, std::max(g.av, g.bv) + reach);
      for(int i = lo.first; i <= hi.first; ++i)
        for(int j = lo.second; j <= hi.second; ++j)
          buckets[std::size_t(i) * nv + j].push_back(s);
    }
    auto distance_to_segment = [](const Segment& g, double u, double v) {
      const double du = g.bu - g.au, dv = g.bv - g.av;
      const double length2 = du * du + dv * dv;
      double t = length2 > 0 ? ((u - g.au) * du + (v - g.av) * dv) / length2 : 0.;
      t = std::clamp(t, 0., 1.);
      const double eu = g.au + t * du - u, ev = g.av + t * dv - v;
      return std::sqrt(eu * eu + ev * ev);
    };

    std::vector<Point_2> steiner;
    typename Cdt::Face_handle hint;
    for(const Steiner_candidate& c : candidates) {
      if(c.u < umin || c.u > umax || c.v < vmin || c.v > vmax)
        continue;
      const auto [i, j] = bucket_index(c.u, c.v);
      bool clear = true;
      for(std::size_t s : buckets[std::size_t(i) * nv + j])
        if(distance_to_segment(segments[s], c.u, c.v) < c.clearance) {
          clear = false;
          break;
        }
      if(!clear)
        continue;
      typename Cdt::Locate_type type;
      int index;
      hint = cdt.locate(Point_2(c.u, c.v), type, index, hint);
      if(type == Cdt::FACE && hint->info().in_domain())
        steiner.push_back(Point_2(c.u, c.v));
    }
    typename Cdt::Face_handle near;
    for(const Point_2& p : steiner) {
      const std::size_t before = cdt.number_of_vertices();
      const auto vh = cdt.insert(p, near);
      if(cdt.number_of_vertices() == before)
        continue; // a repeated candidate
      vh->info() = builder.add_point(map(p.x(), p.y()));
      near = vh->face();
    }
    if(!steiner.empty())
      mark_nesting_levels(cdt);
  }

  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if(!f->info().in_domain())
      continue;
    const std::size_t a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
    if(reverse)
      builder.add_triangle(a, c, b, patch);
    else
      builder.add_triangle(a, b, c, patch);
  }
}

/// The same with Steiner points on a grid of step `spacing` (none if `spacing <= 0`).
template <class GeomTraits, class Map>
void add_face_with_holes(Surface_builder<GeomTraits>& builder, const std::vector<Loop>& loops, const Map& map,
                         double spacing, bool reverse, Patch_id patch, const std::string& face_name)
{
  add_face_with_holes(builder, loops, map, steiner_grid(loops, spacing), reverse, patch, face_name);
}

/// The loop vertex of builder vertex `i` in a plane with origin `origin` and
/// orthonormal axes `axis_u`, `axis_v`.
template <class GeomTraits>
Loop_vertex plane_loop_vertex(const Surface_builder<GeomTraits>& builder, std::size_t i,
                              const typename GeomTraits::Point_3& origin, const typename GeomTraits::Vector_3& axis_u,
                              const typename GeomTraits::Vector_3& axis_v)
{
  const auto d = builder.point(i) - origin;
  return {i, CGAL::to_double(d * axis_u), CGAL::to_double(d * axis_v)};
}

/// A planar face: each loop is a polyline of builder vertices (closed, the
/// last vertex not repeated), triangulated in the plane through `origin`
/// spanned by the orthonormal `axis_u`, `axis_v`; triangles point along
/// `axis_u x axis_v`, or against it with `reverse`.
template <class GeomTraits>
void add_planar_face(Surface_builder<GeomTraits>& builder, const std::vector<Polyline>& loops,
                     const typename GeomTraits::Point_3& origin, const typename GeomTraits::Vector_3& axis_u,
                     const typename GeomTraits::Vector_3& axis_v, double spacing, bool reverse, Patch_id patch,
                     const std::string& face_name)
{
  std::vector<Loop> param_loops;
  for(const Polyline& polyline : loops) {
    Loop loop;
    for(std::size_t i : polyline)
      loop.push_back(plane_loop_vertex(builder, i, origin, axis_u, axis_v));
    param_loops.push_back(loop);
  }
  auto map = [&](double u, double v) { return origin + axis_u * u + axis_v * v; };
  add_face_with_holes(builder, param_loops, map, spacing, reverse, patch, face_name);
}

/// Joins polylines that follow each other (the last vertex of each is the
/// first of the next, and the last of the last is the first of the first)
/// into one closed loop without repeated vertices.
inline Polyline join_loop(const std::vector<Polyline>& pieces, const std::string& where)
{
  Polyline loop;
  for(const Polyline& piece : pieces) {
    if(!loop.empty() && loop.back() != piece.front())
      throw Error(where + ": boundary pieces do not join (internal error)");
    loop.insert(loop.end(), piece.begin() + (loop.empty() ? 0 : 1), piece.end());
  }
  if(loop.size() < 3 || loop.back() != loop.front())
    throw Error(where + ": boundary pieces do not close (internal error)");
  loop.pop_back();
  return loop;
}

inline Polyline reversed(Polyline line)
{
  std::reverse(line.begin(), line.end());
  return line;
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_TRIANGULATE_FACE_WITH_HOLES_H
