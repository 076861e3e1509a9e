// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of inflate_layers() (stage 2 of the manual's pipeline page), one
// named step each: the nodes and their layer specs, the prism bottoms and the
// neighbourhoods, the transition rule, the thickness field (phase
// "thickness"), the columns and their thinning (phase "layers"), the cells
// (phase "prisms"). The public function parses the named parameters into
// Inflation_settings and runs it.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_INFLATER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_INFLATER_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Quasinormal_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/build_prism_region.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/flat_junction_aprons.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/layer_heights.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/stack_layers.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/thickness_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/thin_invalid_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Layer_inflation {

/// What inflate_layers() reads from its named parameters, checked.
struct Inflation_settings
{
  Layer_spec default_spec;                          // first height and ratio of the patches that set none
  int number_of_layers = Layer_defaults::number_of_layers;
  bool automatic_thickness = true;
  Thickness_settings thickness;
  double transition_ratio = 0;                      // 0: off
  std::map<std::string, Layer_spec> patch_specs;    // by patch name
  std::vector<double> thickness_factors;            // by surface vertex, or empty
  double flat_junction_angle = 30;                  // degrees; 0: no aprons (flat_junction_aprons.h)
};

/// Per patch id: the nominal thickness of a viscous patch's stack (0 for the others).
inline std::vector<double> nominal_patch_thickness(const std::vector<std::string>& names,
                                                   const std::vector<bool>& viscous, const Inflation_settings& settings)
{
  const std::vector<Layer_spec> specs = patch_specs(names, viscous, settings.default_spec, settings.patch_specs);
  std::vector<double> thickness(specs.size(), 0.0);
  for(std::size_t p = 0; p < specs.size(); ++p)
    if(viscous[p])
      thickness[p] = stack_height(specs[p], patch_number_of_layers(specs[p], settings.number_of_layers));
  return thickness;
}

template <class K>
class Layer_inflater
{
  using Point_3 = typename K::Point_3;
  using Surface = Classified_surface_mesh<K>;
  using Mesh = typename Surface::Mesh;
  using vertex_descriptor = typename Surface::vertex_descriptor;
  using face_descriptor = typename Surface::face_descriptor;

public:
  /// `faces`: the faces to inflate (those of `field`), with the layer patch of each and the aprons' taper.
  Layer_inflater(const Brep<K>& brep, const Surface& surface, const Quasinormal_field<K>& field,
                 const Inflated_faces& faces, const Inflation_settings& settings)
      : brep_(brep), surface_(surface), mesh_(surface.mesh()), field_(field), faces_(faces), settings_(settings)
  {
  }

  template <class Visitor>
  Layer_stack<K> run(Visitor& visitor)
  {
    set_patch_layers();
    number_nodes();
    set_node_specs();
    collect_prism_bottoms();
    if(settings_.transition_ratio > 0)
      apply_transition_rule();
    ramp_node_layers(neighbors_, stack_.node_layers);
    stack_.number_of_layers = n_ == 0 ? settings_.number_of_layers
                                      : *std::max_element(stack_.node_layers.begin(), stack_.node_layers.end());
    for(std::size_t i = 0; i < n_; ++i)
      stack_.nominal_thickness.push_back(stack_height(node_spec_[i], stack_.node_layers[i]));
    run_phase(visitor, "thickness", [&] { compute_thickness(); });
    run_phase(visitor, "layers", [&] { stack_columns(visitor); });
    run_phase(visitor, "prisms", [&] { build_prism_region(surface_, faces_.inflated, stack_); });
    return std::move(stack_);
  }

private:
  static vertex_descriptor vertex(std::size_t i) { return vertex_descriptor(typename Mesh::size_type(i)); }

  /// Each viscous patch's number of layers, from its spec or the global count.
  void set_patch_layers()
  {
    specs_ = patch_specs(surface_.patch_names(), field_.is_viscous_patch, settings_.default_spec, settings_.patch_specs);
    stack_.patch_number_of_layers.assign(specs_.size(), 0);
    for(std::size_t p = 0; p < specs_.size(); ++p)
      if(field_.is_viscous_patch[p])
        stack_.patch_number_of_layers[p] = patch_number_of_layers(specs_[p], settings_.number_of_layers);
  }

  /// The nodes: the vertices with a quasinormal, in vertex order.
  void number_nodes()
  {
    stack_.node_of_surface_vertex.assign(mesh_.number_of_vertices(), -1);
    for(std::size_t v = 0; v < field_.is_node.size(); ++v)
      if(field_.is_node[v]) {
        stack_.node_of_surface_vertex[v] = long(stack_.surface_vertex_of_node.size());
        stack_.surface_vertex_of_node.push_back(v);
      }
    n_ = stack_.number_of_nodes();
  }

  /// Each node's wall point, normal and junction, and the spec of its viscous
  /// patches: the thinnest first layer, the smallest ratio, the most layers.
  void set_node_specs()
  {
    wall_.resize(n_);
    node_spec_.resize(n_);
    std::vector<bool> spec_set(n_, false);
    stack_.node_layers.assign(n_, 0);
    for(std::size_t i = 0; i < n_; ++i) {
      const vertex_descriptor v = vertex(stack_.surface_vertex_of_node[i]);
      wall_[i] = mesh_.point(v);
      stack_.normals.push_back(field_.normals[std::size_t(v)]);
      stack_.junctions.push_back(field_.constraints[std::size_t(v)]);
      for(auto f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_)) {
        if(f == mesh_.null_face() || !faces_.inflated[std::size_t(f)])
          continue;
        const Patch_id layer_patch = faces_.layer_patch[std::size_t(f)]; // an apron's face: its wall's
        const Layer_spec& s = specs_[std::size_t(layer_patch)];
        Layer_spec& node = node_spec_[i];
        node.first_layer_height = spec_set[i] ? (std::min)(node.first_layer_height, s.first_layer_height)
                                              : s.first_layer_height;
        node.growth_ratio = spec_set[i] ? (std::min)(node.growth_ratio, s.growth_ratio) : s.growth_ratio;
        spec_set[i] = true;
        stack_.node_layers[i] =
          (std::max)(stack_.node_layers[i], stack_.patch_number_of_layers[std::size_t(layer_patch)]);
      }
    }
  }

  /// The prism bottoms (node indices, prism order) and the neighbourhoods the
  /// thickness field works on.
  void collect_prism_bottoms()
  {
    neighbors_.assign(n_, {});
    node_faces_.assign(n_, {});
    const auto node = [&](vertex_descriptor v) { return std::size_t(stack_.node_of_surface_vertex[std::size_t(v)]); };
    for(auto f : mesh_.faces()) {
      if(!faces_.inflated[std::size_t(f)])
        continue;
      const auto h = mesh_.halfedge(f);
      const std::array<std::size_t, 3> t{
        {node(mesh_.source(h)), node(mesh_.target(mesh_.next(h))), node(mesh_.target(h))}};
      for(int a = 0; a < 3; ++a) {
        neighbors_[t[std::size_t(a)]].push_back(t[std::size_t((a + 1) % 3)]);
        neighbors_[t[std::size_t((a + 1) % 3)]].push_back(t[std::size_t(a)]);
        node_faces_[t[std::size_t(a)]].push_back(bottoms_.size());
      }
      bottoms_.push_back(t);
    }
  }

  /// The transition rule: each node takes the number of layers whose last
  /// height is the ratio times the local tetrahedron size, the mean length of
  /// its surface edges (the fill starts at the front's sizes).
  void apply_transition_rule()
  {
    for(std::size_t i = 0; i < n_; ++i) {
      const vertex_descriptor v = vertex(stack_.surface_vertex_of_node[i]);
      double length = 0;
      int edges = 0;
      for(auto h : CGAL::halfedges_around_target(mesh_.halfedge(v), mesh_)) {
        length += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh_.point(mesh_.source(h)), mesh_.point(v))));
        ++edges;
      }
      if(edges > 0)
        stack_.node_layers[i] = layers_for_last_height(node_spec_[i], settings_.transition_ratio * length / edges,
                                                       stack_.node_layers[i]);
    }
  }

  /// The factor node `i` asks on its nominal thickness: the user's times the apron's taper.
  double thickness_factor(std::size_t i) const
  {
    const std::size_t v = stack_.surface_vertex_of_node[i];
    return (settings_.thickness_factors.empty() ? 1.0 : settings_.thickness_factors[v]) * faces_.taper[v];
  }

  /// The thickness field: the user's factors and the aprons' taper, then
  /// (automatic) the limits at converging normals, in gaps and on the gradient.
  void compute_thickness()
  {
    const std::vector<double>& factors = settings_.thickness_factors;
    stack_.thickness = stack_.nominal_thickness;
    for(std::size_t i = 0; i < n_ && !factors.empty(); ++i) {
      const double f = factors[stack_.surface_vertex_of_node[i]];
      if(!(f > 0) || !std::isfinite(f))
        throw Input_error("inflate_layers: thickness_factors[" + std::to_string(stack_.surface_vertex_of_node[i]) +
                          "] must be positive and finite, not " + std::to_string(f));
    }
    for(std::size_t i = 0; i < n_; ++i)
      stack_.thickness[i] *= thickness_factor(i);
    if(!settings_.automatic_thickness)
      return;
    // the face criterion works on faces oriented out of the domain: (a, b, c) = reversed bottoms
    std::vector<std::array<std::size_t, 3>> faces;
    for(const auto& t : bottoms_)
      faces.push_back({{t[0], t[2], t[1]}});
    limit_by_face_shrinking<K>(wall_, stack_.normals, faces, settings_.thickness.min_layer_face_ratio,
                               stack_.thickness);
    limit_by_gap<K>(
      mesh_, stack_.surface_vertex_of_node, stack_.normals, settings_.thickness.gap_fraction,
      [&](std::size_t i, face_descriptor f) { return is_own_face(i, f); }, stack_.thickness);
    limit_gradient<K>(wall_, neighbors_, settings_.thickness.max_thickness_gradient, stack_.thickness);
  }

  /// Whether face `f` is one the gap search of node `i` ignores: on the patch
  /// or at the edge it slides on, or around the node itself.
  bool is_own_face(std::size_t i, face_descriptor f) const
  {
    const Patch_id p = surface_.patch(f);
    const Junction_constraint& c = stack_.junctions[i];
    if(c.kind == Junction_kind::surface && p == c.entity)
      return true;
    if(c.kind == Junction_kind::edge) {
      const auto& s = brep_.edge(std::size_t(c.entity)).surfaces;
      if(p == s[0] || p == s[1])
        return true;
    }
    for(auto v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_))
      if(std::size_t(v) == stack_.surface_vertex_of_node[i])
        return true;
    return false;
  }

  /// Node `i`'s column of `top + 1` points: its own top repeated above its
  /// layers (the collapse).
  std::vector<Point_3> column(std::size_t i) const
  {
    const Layer_spec& spec = node_spec_[i];
    std::vector<Point_3> points =
      make_column(brep_, wall_[i], stack_.normals[i],
                  spec.first_layer_height * stack_.thickness[i] / stack_.nominal_thickness[i], spec.growth_ratio,
                  stack_.node_layers[i], stack_.junctions[i]);
    points.resize(std::size_t(stack_.number_of_layers) + 1, points.back());
    return points;
  }

  /// The columns (thinned where a cell above a valid first prism is invalid),
  /// then their points layer after layer.
  template <class Visitor>
  void stack_columns(Visitor& visitor)
  {
    const int top = stack_.number_of_layers;
    const auto make = [&](std::size_t i) { return column(i); };
    std::vector<std::vector<Point_3>> columns;
    if(settings_.automatic_thickness) {
      columns = thin_invalid_columns<K>(wall_, bottoms_, node_faces_, neighbors_,
                                        settings_.thickness.max_thickness_gradient, settings_.thickness.thinning_factor,
                                        settings_.thickness.max_thinning_rounds, make, stack_.node_layers,
                                        stack_.thickness);
    } else {
      columns.resize(n_);
      for(std::size_t i = 0; i < n_; ++i)
        columns[i] = column(i);
    }
    for(std::size_t i = 0; i < n_; ++i)
      if(stack_.thickness[i] < stack_.nominal_thickness[i] * thickness_factor(i))
        ++stack_.number_of_thinned_nodes;
    // layer after layer, the nodes whose column reaches the layer; above its top a node keeps its top vertex
    auto& points = stack_.mesh.points();
    bool uniform = true;
    for(std::size_t i = 0; i < n_; ++i)
      uniform = uniform && stack_.node_layers[i] == top;
    points.reserve(n_ * std::size_t(top + 1));
    if(!uniform)
      stack_.vertex_of_node_layer.resize(n_ * std::size_t(top + 1));
    for(int k = 0; k <= top; ++k) {
      for(std::size_t i = 0; i < n_; ++i) {
        if(uniform)
          points.push_back(columns[i][std::size_t(k)]);
        else if(k <= stack_.node_layers[i]) {
          stack_.vertex_of_node_layer[std::size_t(k) * n_ + i] = Vertex_index(points.size());
          points.push_back(columns[i][std::size_t(k)]);
        } else
          stack_.vertex_of_node_layer[std::size_t(k) * n_ + i] = stack_.vertex(i, k - 1);
      }
      if(k > 0)
        visitor.on_layer(k, top);
    }
  }

  const Brep<K>& brep_;
  const Surface& surface_;
  const Mesh& mesh_;
  const Quasinormal_field<K>& field_;
  const Inflated_faces& faces_;
  const Inflation_settings& settings_;
  Layer_stack<K> stack_;
  std::size_t n_ = 0;
  std::vector<Layer_spec> specs_;     // by patch
  std::vector<Point_3> wall_;         // by node
  std::vector<Layer_spec> node_spec_; // by node
  std::vector<std::array<std::size_t, 3>> bottoms_;
  std::vector<std::vector<std::size_t>> neighbors_, node_faces_;
};

} // namespace Layer_inflation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_LAYER_INFLATION_LAYER_INFLATER_H
