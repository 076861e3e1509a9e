// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The driver of remove_invalid_prisms(): rounds of the front-ordered check
// (crossing_search.h) and of the faces' skewness (face_skewness.h), tag
// growth (grow_tags.h), stepped front
// (stepped_front.h) and collapse (collapse_columns.h) until every cell
// passes; then the layer region is written back (write_layer_region.h) and
// the report made (layer_report.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_PRISM_LAYER_CLEANER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_PRISM_LAYER_CLEANER_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Prism_layer_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/uniform_numbering.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/collapse_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/crossing_search.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/face_skewness.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/grow_tags.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/layer_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/stepped_front.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/write_layer_region.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Prism_checks {

struct Removal_settings
{
  Quality_bounds bounds;
  int neighbour_rings = 0;
  int max_layer_step = 1;
  double max_face_skewness = 3.9; // OpenFOAM's measure; checkMesh fails a mesh with a face above 4
  // the least fraction of its inflated thickness a node is thinned to (to level a tilted column top) before
  // it loses a layer instead; 1 never thins
  double min_thinning = 0.3;
  bool split_into_tetrahedra = false; // the faces on patches are judged as the split will leave them
  bool parallel = true;
};

template <class K>
class Prism_layer_cleaner
{
  using Point_3 = typename K::Point_3;
  using Search = Crossing_search<K>;

public:
  Prism_layer_cleaner(Layer_stack<K>& stack, const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                      const Removal_settings& settings)
    : stack_(stack), brep_(brep), surface_(surface), settings_(settings)
  {
  }

  /// Runs the rounds; after each, `visitor.on_phase_end` gets a line saying what it found.
  template <class Visitor>
  Prism_layer_report run(Visitor& visitor)
  {
    read_columns();
    const int top = stack_.number_of_layers;
    const std::size_t n = stack_.number_of_nodes();
    // each node starts at its own number of layers (per-patch counts)
    height_ = stack_.node_layers.empty() ? std::vector<int>(n, top) : stack_.node_layers;
    const std::vector<int> inflated_height = height_;
    scale_.assign(n, 1.0);
    inflated_thickness_ = stack_.thickness;
    const Stack_numbering numbering{n, &height_};
    Column_history history;
    history.tag_layer.assign(columns_.size(), top + 1);
    history.tag_reason.assign(columns_.size(), Prism_removal_reason::invalid_volume);
    history.ring_layer.assign(columns_.size(), top + 1);

    Search search(stack_.mesh.points(), n, sliding_, domain_faces(), settings_.parallel);
    Prism_layer_report report;
    report.number_of_layers = top;
    const auto start = std::chrono::steady_clock::now();
    std::vector<Layer_cell> cells;
    for(;;) {
      ++report.number_of_rounds;
      const auto round_start = std::chrono::steady_clock::now();
      cells.clear();
      for(int k = 1; k <= top; ++k)
        for(std::size_t c = 0; c < columns_.size(); ++c) {
          const Layer_cell cell = collapsed_cell(columns_[c], std::uint32_t(c), k, numbering);
          if(cell.size > 0)
            cells.push_back(cell);
        }
      const std::vector<Cell_verdict> verdict = search.run(cells, columns_.size(), settings_.bounds);
      std::vector<int> tag(columns_.size(), top + 1);
      bool rejected = false;
      for(std::size_t i = 0; i < cells.size(); ++i) {
        if(verdict[i] == Cell_verdict::accepted || verdict[i] == Cell_verdict::skipped)
          continue;
        rejected = true;
        const std::size_t c = cells[i].column;
        const int k = cells[i].layer;
        tag[c] = (std::min)(tag[c], k);
        if(k < history.tag_layer[c]) {
          history.tag_layer[c] = k;
          history.tag_reason[c] = reason_of(verdict[i]);
        }
      }
      // the skewness of the faces of the cells that passed: a skew face tags its cells as a quality failure
      std::vector<int> skew_tag(columns_.size(), top + 1);
      const Skew_faces skew =
        tag_skew_faces(cells, stack_.mesh.points(), n, sliding_, settings_.max_face_skewness, skew_tag,
                       settings_.split_into_tetrahedra, settings_.parallel);
      report.max_face_skewness = skew.worst;
      for(std::size_t c = 0; c < columns_.size(); ++c)
        if(skew_tag[c] < tag[c]) {
          rejected = true;
          tag[c] = skew_tag[c];
          if(skew_tag[c] < history.tag_layer[c]) {
            history.tag_layer[c] = skew_tag[c];
            history.tag_reason[c] = Prism_removal_reason::quality;
          }
        }
      std::size_t columns_cut = 0;
      for(std::size_t c = 0; c < columns_.size(); ++c)
        columns_cut += tag[c] <= top ? 1 : 0;
      const std::string round = "round " + std::to_string(report.number_of_rounds) + ": " +
                                std::to_string(cells.size()) + " cells, " + std::to_string(columns_cut) +
                                " columns cut";
      visitor.on_phase_begin(round.c_str());
      visitor.on_phase_end(round.c_str(),
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - round_start).count());
      if(!rejected)
        break;
      std::vector<int> grown = tag;
      grow_tags(columns_, n, settings_.neighbour_rings, grown);
      for(std::size_t c = 0; c < columns_.size(); ++c)
        if(grown[c] < tag[c])
          history.ring_layer[c] = (std::min)(history.ring_layer[c], grown[c]);
      const std::vector<int> before = height_;
      const std::size_t thinned_before = number_of_thinnings_;
      lower_node_heights(columns_, inner_edges_, grown, neighbors_, settings_.max_layer_step, top,
                         stack_.mesh.points(), settings_.bounds.max_twist_angle, height_,
                         [this](std::size_t v) { return thin_node(v); });
      if(height_ == before && number_of_thinnings_ == thinned_before)
        throw Meshing_error("remove_invalid_prisms: cells at the wall were rejected and could not be removed "
                            "(internal error)");
    }
    report.check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.number_of_exact_tests = search.number_of_exact_tests();
    report.number_of_certified_rounds = search.number_of_certified_rounds();

    const std::vector<Point_3> stack_points = stack_.mesh.points(); // the old numbering, for the report
    const Region_numbering region = write_layer_region(stack_, columns_, column_patch_, cells, numbering);
    fill_layer_report(stack_, surface_, columns_, column_patch_, cells, stack_points, numbering, inflated_height,
                      history, region, report, settings_.parallel);
    report.node_thinning = scale_;
    for(double s : scale_)
      if(s < 1) {
        ++report.number_of_thinned_nodes;
        report.min_node_thinning = (std::min)(report.min_node_thinning, s);
      }
    return report;
  }

private:
  // Pulls the column of node `v` towards its wall point, every layer kept: its points become the wall point
  // plus a fraction of their inflated offsets (a sliding node's snapped back onto what it slides on). Returns
  // false when the node is already at the least fraction.
  bool thin_node(std::size_t v)
  {
    const double step = 0.7;
    if(settings_.min_thinning >= 1 || scale_[v] <= settings_.min_thinning)
      return false;
    if(inflated_points_.empty())
      inflated_points_ = stack_.mesh.points();
    scale_[v] = (std::max)(settings_.min_thinning, scale_[v] * step);
    const std::size_t n = stack_.number_of_nodes();
    const Point_3& wall = inflated_points_[v];
    const Junction_constraint& j = stack_.junctions[v];
    for(int k = 1; k <= stack_.number_of_layers; ++k) {
      const std::size_t i = std::size_t(k) * n + v;
      Point_3 p = wall + scale_[v] * (inflated_points_[i] - wall);
      if(j.kind == Junction_kind::surface)
        p = brep_.closest_point_on_surface(std::size_t(j.entity), p);
      else if(j.kind == Junction_kind::edge)
        p = brep_.closest_point_on_edge(std::size_t(j.entity), p);
      stack_.mesh.point(Vertex_index(i)) = p;
    }
    if(v < stack_.thickness.size())
      stack_.thickness[v] = scale_[v] * inflated_thickness_[v];
    ++number_of_thinnings_;
    return true;
  }

  static Prism_removal_reason reason_of(Cell_verdict v)
  {
    switch(v) {
    case Cell_verdict::invalid: return Prism_removal_reason::invalid_volume;
    case Cell_verdict::quality: return Prism_removal_reason::quality;
    case Cell_verdict::crossing_boundary: return Prism_removal_reason::crossing_boundary;
    default: return Prism_removal_reason::crossing_cell;
    }
  }

  // The columns from the wall faces of the inflated stack; its cells must be
  // those of each column, layer 1 first, collapsed above each node's layers.
  void read_columns()
  {
    const auto fail = [](const std::string& what) {
      throw Input_error("remove_invalid_prisms: the layer stack is not as inflate_layers() made it: " + what);
    };
    if(stack_.node_of_surface_vertex.size() != surface_.number_of_vertices())
      fail("it was inflated on another surface mesh");
    to_uniform_numbering(stack_, surface_);
    const auto& mesh = stack_.mesh;
    const auto& surface_mesh = surface_.mesh();
    const std::size_t n = stack_.number_of_nodes();
    const int layers = stack_.number_of_layers;
    const std::size_t number_of_columns = stack_.surface_face_of_column.size();
    if(mesh.number_of_vertices() != (std::size_t(layers) + 1) * n || stack_.junctions.size() != n ||
       stack_.surface_vertex_of_node.size() != n)
      fail("its vertices are not number_of_layers + 1 per node");
    std::vector<int> inflated(n, layers);
    if(!stack_.node_layers.empty()) {
      if(stack_.node_layers.size() != n)
        fail("node_layers has not one value per node");
      for(int h : stack_.node_layers)
        if(h < 1 || h > layers)
          fail("a node's number of layers is not in [1, number_of_layers]");
      inflated = stack_.node_layers;
    }
    const Stack_numbering numbering{n, &inflated};
    columns_.resize(number_of_columns);
    column_patch_.resize(number_of_columns);
    std::array<std::size_t, 3> next{{0, 0, 0}}; // the next tetrahedron, pyramid, prism to read
    for(std::size_t c = 0; c < number_of_columns; ++c) {
      const std::size_t f = stack_.surface_face_of_column[c];
      if(f >= surface_mesh.number_of_faces())
        fail("column " + std::to_string(c) + " names a face the surface mesh does not have");
      const typename Classified_surface_mesh<K>::face_descriptor face(
        static_cast<typename Classified_surface_mesh<K>::Mesh::size_type>(f));
      column_patch_[c] = surface_.patch(face);
      // as inflate_layers(): the face (a, b, c) is oriented out of the domain, the bottom is (a, c, b)
      const auto h = surface_mesh.halfedge(face);
      const long a = stack_.node_of_surface_vertex[std::size_t(surface_mesh.source(h))],
                 b = stack_.node_of_surface_vertex[std::size_t(surface_mesh.target(h))],
                 d = stack_.node_of_surface_vertex[std::size_t(surface_mesh.target(surface_mesh.next(h)))];
      if(a < 0 || b < 0 || d < 0)
        fail("column " + std::to_string(c) + " stands on a face whose vertices are not all nodes");
      columns_[c].node = {{std::size_t(a), std::size_t(d), std::size_t(b)}};
      for(int k = 1; k <= layers; ++k) {
        const Layer_cell expected = collapsed_cell(columns_[c], std::uint32_t(c), k, numbering);
        if(expected.size == 0)
          break;
        const auto matches = [&](const auto& cells, std::size_t& i) {
          if(i >= cells.size() || cells[i].layer != k)
            return false;
          for(int j = 0; j < expected.size; ++j)
            if(cells[i].vertices[std::size_t(j)] != expected.vertices[std::size_t(j)])
              return false;
          ++i;
          return true;
        };
        const bool found = expected.size == 6   ? matches(mesh.prisms(), next[2])
                           : expected.size == 5 ? matches(mesh.pyramids(), next[1])
                                                : matches(mesh.tetrahedra(), next[0]);
        if(!found)
          fail("the cell of column " + std::to_string(c) + " at layer " + std::to_string(k) +
               " is not the one of its column and layer (was it cleaned already?)");
      }
    }
    if(next[2] != mesh.prisms().size() || next[1] != mesh.pyramids().size() || next[0] != mesh.tetrahedra().size())
      fail("it holds cells that are in no column (was it cleaned already?)");
    neighbors_.assign(n, {});
    for(const Column& c : columns_)
      for(int i = 0; i < 3; ++i) {
        const std::size_t a = c.node[std::size_t(i)], b = c.node[std::size_t((i + 1) % 3)];
        neighbors_[a].push_back(b);
        neighbors_[b].push_back(a);
      }
    for(auto& list : neighbors_) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    inner_edges_ = inner_edges(columns_);
    sliding_.assign(n, {{-1, -1}});
    for(std::size_t i = 0; i < n; ++i) {
      const Junction_constraint& j = stack_.junctions[i];
      if(j.kind == Junction_kind::surface)
        sliding_[i] = {{Patch_id(j.entity), -1}};
      else if(j.kind == Junction_kind::edge)
        sliding_[i] = brep_.edge(std::size_t(j.entity)).surfaces;
    }
  }

  // Every face of the surface mesh, inflated or not; wall vertices take their stack number.
  std::vector<typename Search::Domain_face> domain_faces() const
  {
    const auto& mesh = surface_.mesh();
    const std::size_t other = (std::size_t(stack_.number_of_layers) + 1) * stack_.number_of_nodes();
    std::vector<typename Search::Domain_face> faces;
    faces.reserve(mesh.number_of_faces());
    for(auto f : mesh.faces()) {
      typename Search::Domain_face d;
      d.patch = surface_.patch(f);
      int k = 0;
      for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        const long node = stack_.node_of_surface_vertex[std::size_t(v)];
        d.id[std::size_t(k)] = node >= 0 ? std::uint32_t(node) : std::uint32_t(other + std::size_t(v));
        d.point[std::size_t(k)] = &mesh.point(v);
        ++k;
      }
      if(k == 3 && !CGAL::collinear(*d.point[0], *d.point[1], *d.point[2]))
        faces.push_back(d);
    }
    return faces;
  }

  Layer_stack<K>& stack_;
  const Brep<K>& brep_;
  const Classified_surface_mesh<K>& surface_;
  Removal_settings settings_;
  std::vector<Column> columns_;
  std::vector<Patch_id> column_patch_;
  std::vector<std::vector<std::size_t>> neighbors_;
  std::vector<Inner_edge> inner_edges_;
  std::vector<std::array<Patch_id, 2>> sliding_;
  std::vector<int> height_;
  std::vector<double> scale_;               // per node: the fraction of its inflated thickness it keeps
  std::vector<Point_3> inflated_points_;    // the points before any thinning (copied at the first)
  std::vector<double> inflated_thickness_;  // stack_.thickness before any thinning
  std::size_t number_of_thinnings_ = 0;
};

} // namespace Prism_checks
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PRISM_CHECKS_PRISM_LAYER_CLEANER_H
