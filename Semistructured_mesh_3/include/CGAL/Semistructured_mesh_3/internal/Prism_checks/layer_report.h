// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fills the Prism_layer_report from the final node heights and the history
// of the tags: per viscous patch, the prisms kept, collapsed and removed by
// reason, the coverage, the thickness reached and the worst quality; and the
// worst aspect ratio of the front triangles.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_LAYER_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_LAYER_REPORT_H

#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Prism_layer_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Finite_volume_geometry.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/cell_tests.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/write_layer_region.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

/// What happened to each column over the rounds.
struct Column_history
{
  std::vector<int> tag_layer;                     // the lowest layer rejected by a check (above the top: none)
  std::vector<Prism_removal_reason> tag_reason;   // and why
  std::vector<int> ring_layer;                    // the lowest layer the neighbour rings took (above the top: none)
};

/// Longest edge squared times sqrt(3) over four times the area: 1 for an equilateral triangle.
inline double triangle_aspect_ratio(const Vector_3d& a, const Vector_3d& b, const Vector_3d& c)
{
  const double longest = (std::max)({(b - a).dot(b - a), (c - b).dot(c - b), (a - c).dot(a - c)});
  const double area = 0.5 * (b - a).cross(c - a).length();
  return area > 0 ? longest * std::sqrt(3.0) / (4 * area) : std::numeric_limits<double>::infinity();
}

template <class K>
void fill_layer_report(const Layer_stack<K>& stack, const Classified_surface_mesh<K>& surface,
                       const std::vector<Column>& columns, const std::vector<Patch_id>& column_patch,
                       const std::vector<Layer_cell>& cells, const std::vector<typename K::Point_3>& stack_points,
                       const Stack_numbering& numbering, const std::vector<int>& inflated_height,
                       const Column_history& history, const Region_numbering& region, Prism_layer_report& report,
                       bool parallel = true)
{
  const int top = stack.number_of_layers;
  const std::vector<int>& height = *numbering.height;
  std::map<Patch_id, Patch_layer_report> by_patch;
  report.columns.assign(columns.size(), Column_coverage());
  std::map<Patch_id, double> worst_of_requested; // the thickness fraction of each patch's worst column
  for(std::size_t c = 0; c < columns.size(); ++c) {
    Column_coverage& coverage = report.columns[c];
    Patch_layer_report& p = by_patch[column_patch[c]];
    p.patch = column_patch[c];
    p.name = surface.patch_names()[std::size_t(column_patch[c])];
    if(std::size_t(column_patch[c]) < stack.patch_number_of_layers.size())
      p.number_of_layers = stack.patch_number_of_layers[std::size_t(column_patch[c])];
    else
      p.number_of_layers = top;
    ++p.wall_faces;
    const auto& node = columns[c].node;
    // the column was inflated with prisms up to its lowest node, collapsed cells above (per-patch counts)
    const int inflated_prisms = (std::min)({inflated_height[node[0]], inflated_height[node[1]], inflated_height[node[2]]});
    p.prisms_inflated += std::size_t(inflated_prisms);
    coverage.prisms_inflated = inflated_prisms;
    bool whole = true; // the prisms below layer k are all kept
    for(int k = 1; k <= top; ++k) {
      int standing = 0;
      for(std::size_t v : node)
        standing += height[v] >= k ? 1 : 0;
      if(standing == 3) {
        ++p.prisms_kept;
        if(whole && k <= inflated_prisms)
          ++coverage.prisms_kept;
        continue;
      }
      whole = false;
      if(standing == 2)
        ++p.pyramids;
      else if(standing == 1)
        ++p.tetrahedra;
      if(k > inflated_prisms)
        continue; // not a prism of the inflated stack
      Prism_removal_reason reason = Prism_removal_reason::stepped_front;
      if(history.tag_layer[c] == k)
        reason = history.tag_reason[c];
      else if(history.tag_layer[c] < k)
        reason = Prism_removal_reason::above_removed;
      else if(history.ring_layer[c] <= k)
        reason = Prism_removal_reason::neighbour_rings;
      ++p.prisms_removed[std::size_t(reason)];
      if(coverage.reason < 0)
        coverage.reason = int(reason);
    }
    if(height[node[0]] == inflated_height[node[0]] && height[node[1]] == inflated_height[node[1]] &&
       height[node[2]] == inflated_height[node[2]]) {
      ++p.faces_with_all_layers;
      coverage.reason = -1;
    } else if(coverage.reason < 0)
      coverage.reason = int(Prism_removal_reason::stepped_front); // only collapsed cells above its prisms went
    if(region.column_has_cells[c])
      ++p.faces_with_some_layer;
    else
      report.removed_columns.push_back(c);
    double reached = 0, inflated = 0;
    for(std::size_t v : node) {
      const Vector_3d wall = Vector_3d::from_point(stack_points[numbering.vertex(v, 0)]);
      reached += (Vector_3d::from_point(stack_points[numbering.clamped(v, top)]) - wall).length();
      inflated += (Vector_3d::from_point(stack_points[numbering.vertex(v, top)]) - wall).length();
    }
    p.thickness_fraction.add(inflated > 0 ? reached / inflated : 1.0);
    double of_requested = 0;
    std::array<double, 3> centroid{{0, 0, 0}};
    for(std::size_t v : node) {
      const Vector_3d wall = Vector_3d::from_point(stack_points[numbering.vertex(v, 0)]);
      const double asked = v < stack.nominal_thickness.size() ? stack.nominal_thickness[v] : 0;
      const double got = (Vector_3d::from_point(stack_points[numbering.clamped(v, top)]) - wall).length();
      of_requested += (asked > 0 ? got / asked : 1.0) / 3;
      centroid[0] += wall.x / 3, centroid[1] += wall.y / 3, centroid[2] += wall.z / 3;
    }
    if(p.thickness_of_requested.count == 0 || of_requested < p.thickness_of_requested.min)
      p.thinnest_column = centroid;
    p.thickness_of_requested.add(of_requested);
    // the worst place: the fewest prisms kept, the thinnest of those
    if(p.worst_column_prisms < 0 || coverage.prisms_kept < p.worst_column_prisms ||
       (coverage.prisms_kept == p.worst_column_prisms && of_requested < worst_of_requested[column_patch[c]])) {
      p.worst_column = centroid;
      p.worst_column_prisms = coverage.prisms_kept;
      p.worst_column_inflated = coverage.prisms_inflated;
      p.worst_column_reason = coverage.reason;
      worst_of_requested[column_patch[c]] = of_requested;
    }
  }
  std::vector<Cell_measures> measures(cells.size());
  for_each_index(0, cells.size(), [&](std::size_t i) { measures[i] = measure_cell<K>(cells[i], stack_points); },
                 parallel);
  for(std::size_t i = 0; i < cells.size(); ++i) {
    Patch_layer_report& p = by_patch[column_patch[cells[i].column]];
    const Cell_measures& m = measures[i];
    p.min_split_dihedral_angle = (std::min)(p.min_split_dihedral_angle, m.min_split_dihedral_angle);
    p.max_prism_twist_angle = (std::max)(p.max_prism_twist_angle, m.twist_angle);
    p.max_prism_skew_angle = (std::max)(p.max_prism_skew_angle, m.skew_angle);
  }
  // a patch that is not inflated has columns on its aprons only (past flat junctions): reported apart
  for(auto& entry : by_patch) {
    const Patch_id p = entry.first;
    const bool viscous = std::size_t(p) < stack.patch_number_of_layers.size() && stack.patch_number_of_layers[std::size_t(p)] > 0;
    (viscous ? report.patches : report.aprons).push_back(entry.second);
  }
  for(const auto& t : stack.top_triangles)
    report.max_front_aspect_ratio =
      (std::max)(report.max_front_aspect_ratio,
                 triangle_aspect_ratio(Vector_3d::from_point(stack.mesh.point(t[0])),
                                       Vector_3d::from_point(stack.mesh.point(t[1])),
                                       Vector_3d::from_point(stack.mesh.point(t[2]))));
  report.node_height = height;
  report.new_vertex_index = region.new_index;
}

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_LAYER_REPORT_H
