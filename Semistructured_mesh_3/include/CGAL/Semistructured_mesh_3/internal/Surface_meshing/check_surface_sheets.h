// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nothing of the model is lost silently (user manual, "B-rep and surface
// meshing", section "Every sheet is meshed"): every sheet of the B-rep (a
// piece of a surface between its B-rep edges, so also every closed body with
// no edge on it) must come out of the surface meshing with its patch and
// nearly its area; otherwise a Meshing_error names the patch, the sheet's
// area, a point on it and, where it can be told, why (a gap to another
// surface below the size, or a sheet smaller than the size). Also: points
// spread over a sheet, with which the Mesh_3 mesher seeds the sheets its
// initialisation missed.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_CHECK_SURFACE_SHEETS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_CHECK_SURFACE_SHEETS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/surface_sizing.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

// Two significant digits for a length or a share, four for an area (no exponent below 10^4).
inline std::string format_length(double value, int digits = 2)
{
  std::ostringstream out;
  if(std::abs(value) >= std::pow(10., digits))
    out << std::fixed << std::setprecision(0) << value;
  else
    out << std::setprecision(digits) << value;
  return out.str();
}

/// Up to `count` points exactly on sheet `k`, spread over it and always the
/// same: reference vertices on no B-rep edge (the centroids of its faces if
/// it has none), the first of them, then each time the one farthest from
/// those taken (farthest-point sampling, ties to the lowest index).
template <class K>
std::vector<typename K::Point_3> spread_points_on_sheet(const Brep<K>& brep, std::size_t k, std::size_t count)
{
  using Point_3 = typename K::Point_3;
  const auto& mesh = brep.reference_mesh();
  std::vector<Point_3> candidates;
  std::set<std::size_t> seen;
  for(auto f : brep.sheet_faces(k))
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if(brep.reference_vertex_dimension(v) == 2 && seen.insert(std::size_t(v)).second)
        candidates.push_back(mesh.point(v));
  if(candidates.empty())
    for(auto f : brep.sheet_faces(k)) {
      const auto h = mesh.halfedge(f);
      candidates.push_back(
        CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))));
    }
  std::vector<Point_3> chosen;
  if(candidates.empty())
    return chosen;
  std::vector<double> distance(candidates.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  while(chosen.size() < count) {
    chosen.push_back(candidates[next]);
    double farthest = 0;
    for(std::size_t i = 0; i < candidates.size(); ++i) {
      distance[i] = (std::min)(distance[i], CGAL::to_double(CGAL::squared_distance(candidates[i], chosen.back())));
      if(distance[i] > farthest) {
        farthest = distance[i];
        next = i;
      }
    }
    if(!(farthest > 0))
      break; // every candidate taken
  }
  return chosen;
}

/// The nearest surface to a sheet, across space: the least distance from the
/// reference vertices of sheet `k` to the sheets that share no reference
/// vertex with it (those that do meet it at a B-rep edge).
template <class K>
struct Sheet_gap
{
  double distance = std::numeric_limits<double>::infinity();
  std::size_t other_sheet = std::size_t(-1);
  typename K::Point_3 point;       ///< on sheet `k`, where the gap is least
  typename K::Point_3 other_point; ///< on the other sheet
};

template <class K>
Sheet_gap<K> measure_sheet_gap(const Brep<K>& brep, std::size_t k)
{
  const auto& mesh = brep.reference_mesh();
  std::set<std::size_t> vertices, neighbours{k};
  for(auto f : brep.sheet_faces(k))
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if(vertices.insert(std::size_t(v)).second)
        for(auto g : CGAL::faces_around_target(mesh.halfedge(v), mesh))
          if(g != mesh.null_face())
            neighbours.insert(brep.sheet_of_reference_face(g));
  Sheet_gap<K> gap;
  for(std::size_t other = 0; other < brep.number_of_sheets(); ++other) {
    if(neighbours.count(other))
      continue;
    for(std::size_t v : vertices) {
      const auto& p = mesh.point(typename Brep<K>::vertex_descriptor(v));
      const auto q = brep.closest_point_on_sheet(other, p);
      const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
      if(d < gap.distance) {
        gap.distance = d;
        gap.other_sheet = other;
        gap.point = p;
        gap.other_point = q;
      }
    }
  }
  return gap;
}

/// The largest curvature of a surface and of the B-rep edges on it.
template <class K>
double surface_and_edge_curvature(const Brep<K>& brep, std::size_t s)
{
  double kappa = brep.surface(s).max_curvature;
  for(std::size_t e : brep.surface(s).edges)
    kappa = (std::max)(kappa, brep.edge(e).max_curvature);
  return kappa;
}

/// The share of its reference area a sheet may lose when meshed with
/// triangles of circumradius up to `length` on a surface of curvature up to
/// `kappa` (its own and its edges'). The vertices lie on the reference, so
/// the triangles are inscribed: a flat disk of radius rho under a spherical
/// cap of radius r has (1 + cos(theta)) / 2 = 1 - rho^2 / (4 r^2) of the
/// cap's area to second order, and a polygon inscribed in a curved B-rep
/// edge loses less (1 - (h/r)^2 / 6 for a disk). Hence (kappa length)^2 / 4,
/// plus 1% for the improvement pass, at most a half: a sheet that comes out
/// with less than half its area is taken as lost whatever the curvature.
inline double sheet_area_tolerance(double kappa, double length)
{
  return (std::min)(0.5, 0.25 * CGAL::square(kappa * length) + 0.01);
}

/// The area of `out` on each sheet of `brep`. A face counts on the sheet of
/// its patch that its first vertex inside the surface lies on (a vertex of a
/// thin wall lies on its own side, where a centroid may be nearer the other),
/// or its centroid if it has no such vertex.
template <class K>
std::vector<double> mesh_area_per_sheet(const Brep<K>& brep, const Classified_surface_mesh<K>& out)
{
  const auto& mesh = out.mesh();
  std::vector<double> areas(brep.number_of_sheets(), 0.);
  for(auto f : mesh.faces()) {
    const Patch_id patch = out.patch(f);
    if(patch < 0 || std::size_t(patch) >= brep.number_of_surfaces())
      continue; // not a patch of the B-rep: counts on no sheet
    const auto h = mesh.halfedge(f);
    const auto &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
               &c = mesh.point(mesh.target(mesh.next(h)));
    auto where = CGAL::centroid(a, b, c);
    for(auto v : CGAL::vertices_around_face(h, mesh))
      if(out.brep_dimension(v) == Brep_dimension::surface) {
        where = mesh.point(v);
        break;
      }
    areas[brep.sheet_at(std::size_t(patch), where)] +=
      std::sqrt(CGAL::to_double(CGAL::cross_product(b - a, c - a).squared_length())) / 2;
  }
  return areas;
}

/// Per sheet of `brep`: whether `out` misses it or has less than
/// `1 - sheet_area_tolerance()` of its reference area there, for the edge
/// lengths of `sizing` without curvature bound (an upper bound on what
/// either mesher makes).
template <class K>
std::vector<bool> short_sheets(const Brep<K>& brep, const Classified_surface_mesh<K>& out, const Surface_sizing& sizing)
{
  Surface_sizing plain = sizing;
  plain.curvature_tolerance = 0;
  const std::vector<double> lengths = surface_edge_lengths(brep, plain);
  const std::vector<double> areas = mesh_area_per_sheet(brep, out);
  std::vector<bool> short_of_area(brep.number_of_sheets(), false);
  for(std::size_t k = 0; k < brep.number_of_sheets(); ++k) {
    const std::size_t s = brep.surface_of_sheet(k);
    const double tolerance = sheet_area_tolerance(surface_and_edge_curvature(brep, s), lengths[s]);
    short_of_area[k] = brep.sheet_area(k) > 0 && !(areas[k] >= (1 - tolerance) * brep.sheet_area(k));
  }
  return short_of_area;
}

/// Throws `Meshing_error` if a sheet of `brep` is missing from `out` or has
/// less than `1 - sheet_area_tolerance()` of its reference area there, for
/// the edge lengths of `sizing` without curvature bound (an upper bound on
/// what either mesher makes). `what` starts the message ("surface meshing
/// with Mesh_3", ...). The message names each such sheet (at most three):
/// its patch, both areas, a point on it, and the gap to the nearest other
/// surface when that is below the size (a size that resolves it: a third of
/// the gap), or that the sheet is smaller than the size.
template <class K>
void check_surface_sheets(const Brep<K>& brep, const Classified_surface_mesh<K>& out, const Surface_sizing& sizing,
                          const std::string& what)
{
  Surface_sizing plain = sizing;
  plain.curvature_tolerance = 0;
  const std::vector<double> lengths = surface_edge_lengths(brep, plain);
  const std::vector<double> areas = mesh_area_per_sheet(brep, out);
  const std::vector<bool> short_of_area = short_sheets(brep, out, sizing);
  std::string message;
  std::size_t failures = 0;
  for(std::size_t k = 0; k < brep.number_of_sheets(); ++k) {
    if(!short_of_area[k])
      continue;
    const std::size_t s = brep.surface_of_sheet(k);
    const double reference = brep.sheet_area(k);
    const double tolerance = sheet_area_tolerance(surface_and_edge_curvature(brep, s), lengths[s]);
    if(++failures > 3)
      continue;
    const std::string name = "'" + brep.surface(s).name + "'";
    const auto points = spread_points_on_sheet(brep, k, 1);
    std::string text = (areas[k] > 0 ? "a sheet of patch " + name + " shrank to " + format_length(areas[k], 4)
                                     : "a sheet of patch " + name + " is missing") +
                       " (its area is " + format_length(reference, 4) + "; at least " +
                       format_length((1 - tolerance) * reference, 4) + " expected, " +
                       format_length(100 * tolerance) + "% less for the curvature at size " +
                       format_length(lengths[s]) + ")";
    const Sheet_gap<K> gap = measure_sheet_gap(brep, k);
    const std::size_t other = gap.other_sheet != std::size_t(-1) ? brep.surface_of_sheet(gap.other_sheet) : s;
    const double size = (std::max)(lengths[s], lengths[other]);
    if(gap.distance < size) {
      text += ", at " + describe_point(gap.point) + ": the gap between " + name + " and '" + brep.surface(other).name +
              "' is " + format_length(gap.distance) + ", below the surface size " + format_length(size) +
              " there: give a size below " + format_length(gap.distance / 3) + " near it";
    } else {
      if(!points.empty())
        text += ", at " + describe_point(points.front());
      if(std::sqrt(reference) < lengths[s])
        text += ": the sheet is smaller than the surface size " + format_length(lengths[s]) +
                " there: give a size below " + format_length(std::sqrt(reference) / 3) + " on " + name;
    }
    message += (message.empty() ? "" : "; ") + text;
  }
  if(failures > 3)
    message += "; and " + std::to_string(failures - 3) + " more sheets";
  if(failures > 0)
    throw Meshing_error(what + ": " + message);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_CHECK_SURFACE_SHEETS_H
