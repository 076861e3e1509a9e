// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// inflate_layers(): the prism layers on the viscous patches (stage 2 of the
// manual's pipeline page, paper section III), with junction nodes sliding on the
// patches that are not inflated.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INFLATE_LAYERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INFLATE_LAYERS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_inflation_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/build_prism_region.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/layer_heights.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/stack_layers.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/thickness_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/thin_invalid_columns.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// Inflates the viscous patches of `surface` into layers of prisms.
///
/// Each node (vertex of a viscous face) gets its quasinormal
/// (`compute_quasinormals()`, or the field passed as `quasinormals`), its
/// number of layers (that of its patches, see `Layer_stack`), its
/// thickness (the layer heights' sum, lowered by the thickness field), and
/// then, layer after layer, a new point at height
/// `s * first_layer_height * growth_ratio^(k-1)` along its normal, `s` being
/// its thickness over the nominal one. A junction node is snapped after each
/// layer to the closest point of the B-rep surface or edge it slides on, so
/// its whole column lies on that patch.
///
/// The thickness field is the product of `thickness_factors` (per node, if
/// given) and, with `automatic_thickness`, of limits that thin the stack
/// where the normals converge (no layer's triangle keeps less than 30% of its
/// area, or of its height seen along a node's normal: a column never crosses
/// the triangle below),
/// where the wall faces another surface nearby (at most 40% of the free
/// distance along the normal) and where the thickness would change by more
/// than 0.2 per unit length from node to node. Then the prisms are built and
/// judged exactly as `check_mesh()` does (every tetrahedron of every
/// admissible split positive); the columns with an invalid cell above a
/// valid first prism are thinned (by 0.7, at most 12 rounds, neighbours
/// following through the gradient limit). A column whose first prism is
/// invalid is kept: its normal is at fault, and the prism removal stage
/// deals with it. Crossings between prisms of distant columns are not
/// looked for here either.
///
/// \param brep the B-rep the surface mesh was made on
/// \param surface the classified surface mesh of all patches
/// \param viscous_patches the names of the patches to inflate
/// \param np an optional sequence of named parameters among the ones below,
///        and those of `compute_quasinormals()`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_layers}
///     \cgalParamDescription{the number of prism layers (in [1, 1000]) of the patches that do not set their own}
///     \cgalParamType{`int`} \cgalParamDefault{10, or from `total_thickness`}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_layer_height}
///     \cgalParamDescription{the height of the layer at the wall}
///     \cgalParamType{`double`} \cgalParamDefault{1e-3 of the diagonal of the bounding box}
///   \cgalParamNEnd
///   \cgalParamNBegin{growth_ratio}
///     \cgalParamDescription{the ratio of a layer's height to the one below, in [1, 5]}
///     \cgalParamType{`double`} \cgalParamDefault{1.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{total_thickness}
///     \cgalParamDescription{instead of `number_of_layers`: the stack takes the number of layers whose total
///                           height is closest to it}
///     \cgalParamType{`double`} \cgalParamDefault{unused}
///   \cgalParamNEnd
///   \cgalParamNBegin{patch_layer_specs}
///     \cgalParamDescription{first height, ratio and number of layers (or total thickness) for some viscous
///                           patches, by name (a field left at 0 takes the global value); a node on several
///                           viscous patches takes the smallest first height and ratio and the largest number
///                           of layers, and the number of layers rises by one per ring of nodes toward a patch
///                           with more (see `Layer_stack`)}
///     \cgalParamType{`std::map<std::string, Layer_spec>`} \cgalParamDefault{empty}
///   \cgalParamNEnd
///   \cgalParamNBegin{thickness_factors}
///     \cgalParamDescription{a factor of the stack's thickness per surface vertex (indexed by vertex index;
///                           only the nodes' values are read), positive}
///     \cgalParamType{`std::vector<double>`} \cgalParamDefault{all 1}
///   \cgalParamNEnd
///   \cgalParamNBegin{automatic_thickness}
///     \cgalParamDescription{thin the stack at converging normals and small gaps (see above)}
///     \cgalParamType{`bool`} \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{gap_fraction}
///     \cgalParamDescription{the most of the free distance in front of the wall (along the normal, to the
///                           first face met: an opposite wall, another body) that the stack may fill, so
///                           that two facing walls each keep every layer in a gap, thinned, in (0, 1)}
///     \cgalParamType{`double`} \cgalParamDefault{0.4}
///   \cgalParamNEnd
///   \cgalParamNBegin{layer_transition_ratio}
///     \cgalParamDescription{the transition rule at the layers' outer edge: each node takes the number of
///                           layers whose last height is closest to this ratio times the local tetrahedron
///                           size (the mean length of its surface edges, which follow the sizing field);
///                           its patches' numbers of layers are then ignored. 0: off}
///     \cgalParamType{`double`, 0 or in [0.05, 10]} \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{quasinormals}
///     \cgalParamDescription{the normals to use, computed before with the same viscous patches}
///     \cgalParamType{`Quasinormal_field<K>`} \cgalParamDefault{computed by `compute_quasinormals()` with `np`}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress hooks (\cgal's `CGAL::parameters::visitor`)}
///     \cgalParamType{a class with the member functions of `Layer_inflation_default_visitor`}
///     \cgalParamDefault{`Layer_inflation_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Input_error for an option out of range, an unknown or non-viscous
///         patch name, or a quasinormal field of another surface.
/// \throws Meshing_error as `compute_quasinormals()`.
template <class K, class NamedParameters = CGAL::parameters::Default_named_parameters>
Layer_stack<K> inflate_layers(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                              const std::vector<std::string>& viscous_patches,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace L = internal::Layer_inflation;
  using Point_3 = typename K::Point_3;

  Layer_spec default_spec;
  default_spec.first_layer_height =
    choose_parameter(get_parameter(np, internal_np::first_layer_height),
                     Layer_defaults::first_layer_height_fraction * brep.bbox_diagonal());
  default_spec.growth_ratio = choose_parameter(get_parameter(np, internal_np::growth_ratio), Layer_defaults::growth_ratio);
  L::check_layer_spec(default_spec, "");
  constexpr bool layers_given = !is_default_parameter<NamedParameters, internal_np::number_of_layers_t>::value;
  constexpr bool thickness_given = !is_default_parameter<NamedParameters, internal_np::total_thickness_t>::value;
  static_assert(!(layers_given && thickness_given),
                "inflate_layers: give number_of_layers or total_thickness, not both");
  int layers = choose_parameter(get_parameter(np, internal_np::number_of_layers), Layer_defaults::number_of_layers);
  if constexpr(thickness_given)
    layers = L::layers_for_thickness(default_spec, get_parameter(np, internal_np::total_thickness));
  if(layers < 1 || layers > 1000)
    throw Input_error("inflate_layers: number_of_layers must lie in [1, 1000], not " + std::to_string(layers));
  const bool automatic = choose_parameter(get_parameter(np, internal_np::automatic_thickness), true);
  L::Thickness_settings settings;
  settings.gap_fraction = choose_parameter(get_parameter(np, internal_np::gap_fraction), settings.gap_fraction);
  if(!(settings.gap_fraction > 0 && settings.gap_fraction < 1))
    throw Input_error("inflate_layers: gap_fraction must lie in (0, 1), not " + std::to_string(settings.gap_fraction));
  const double transition = choose_parameter(get_parameter(np, internal_np::layer_transition_ratio), 0.0);
  if(!(transition == 0 || (transition >= 0.05 && transition <= 10)))
    throw Input_error("inflate_layers: layer_transition_ratio must be 0 (off) or lie in [0.05, 10], not " +
                      std::to_string(transition));
  const auto per_patch =
    choose_parameter(get_parameter(np, internal_np::patch_layer_specs), std::map<std::string, Layer_spec>());
  const std::vector<double> factors =
    choose_parameter(get_parameter(np, internal_np::thickness_factors), std::vector<double>());
  if(!factors.empty() && factors.size() != surface.number_of_vertices())
    throw Input_error("inflate_layers: thickness_factors has " + std::to_string(factors.size()) +
                      " values but the surface mesh has " + std::to_string(surface.number_of_vertices()) +
                      " vertices");

  return internal::with_visitor<Layer_inflation_default_visitor>(np, [&](auto& visitor) {
    using Q = Quasinormal_field<K>;
    Q field;
    using Given = std::decay_t<decltype(get_parameter(np, internal_np::quasinormals))>;
    if constexpr(std::is_same<Given, CGAL::internal_np::Param_not_found>::value)
      field = compute_quasinormals(brep, surface, viscous_patches, np);
    else {
      field = get_parameter(np, internal_np::quasinormals);
      const auto flags = internal::Quasinormals::viscous_patch_flags(surface.patch_names(), viscous_patches,
                                                                     "inflate_layers");
      if(field.normals.size() != surface.number_of_vertices() || field.is_viscous_patch != flags)
        throw Input_error("inflate_layers: the quasinormals given were computed on another surface or with "
                          "other viscous patches");
    }
    const std::vector<Layer_spec> specs =
      L::patch_specs(surface.patch_names(), field.is_viscous_patch, default_spec, per_patch);

    Layer_stack<K> stack;
    stack.patch_number_of_layers.assign(specs.size(), 0);
    for(std::size_t p = 0; p < specs.size(); ++p)
      if(field.is_viscous_patch[p])
        stack.patch_number_of_layers[p] = L::patch_number_of_layers(specs[p], layers);
    const auto& mesh = surface.mesh();
    stack.node_of_surface_vertex.assign(mesh.number_of_vertices(), -1);
    for(std::size_t v = 0; v < field.is_node.size(); ++v)
      if(field.is_node[v]) {
        stack.node_of_surface_vertex[v] = long(stack.surface_vertex_of_node.size());
        stack.surface_vertex_of_node.push_back(v);
      }
    const std::size_t n = stack.number_of_nodes();
    std::vector<Point_3> wall(n);
    std::vector<Layer_spec> node_spec(n);
    std::vector<bool> spec_set(n, false);
    stack.node_layers.assign(n, 0);
    for(std::size_t i = 0; i < n; ++i) {
      const auto v = internal::Quasinormals::Viscous_surface<K>::vertex(stack.surface_vertex_of_node[i]);
      wall[i] = mesh.point(v);
      stack.normals.push_back(field.normals[std::size_t(v)]);
      stack.junctions.push_back(field.constraints[std::size_t(v)]);
      for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
        if(f == mesh.null_face() || !field.is_viscous_patch[std::size_t(surface.patch(f))])
          continue;
        const Layer_spec& s = specs[std::size_t(surface.patch(f))];
        node_spec[i].first_layer_height =
          spec_set[i] ? (std::min)(node_spec[i].first_layer_height, s.first_layer_height) : s.first_layer_height;
        node_spec[i].growth_ratio = spec_set[i] ? (std::min)(node_spec[i].growth_ratio, s.growth_ratio) : s.growth_ratio;
        spec_set[i] = true;
        stack.node_layers[i] =
          (std::max)(stack.node_layers[i], stack.patch_number_of_layers[std::size_t(surface.patch(f))]);
      }
    }

    // prism bottoms (node indices, prism order) and the neighbourhoods the thickness field works on
    std::vector<std::array<std::size_t, 3>> bottoms;
    std::vector<std::vector<std::size_t>> neighbors(n), node_faces(n);
    for(auto f : mesh.faces()) {
      if(!field.is_viscous_patch[std::size_t(surface.patch(f))])
        continue;
      const auto h = mesh.halfedge(f);
      const auto node = [&](auto v) { return std::size_t(stack.node_of_surface_vertex[std::size_t(v)]); };
      const std::array<std::size_t, 3> t{{node(mesh.source(h)), node(mesh.target(mesh.next(h))), node(mesh.target(h))}};
      for(int a = 0; a < 3; ++a) {
        neighbors[t[std::size_t(a)]].push_back(t[std::size_t((a + 1) % 3)]);
        neighbors[t[std::size_t((a + 1) % 3)]].push_back(t[std::size_t(a)]);
        node_faces[t[std::size_t(a)]].push_back(bottoms.size());
      }
      bottoms.push_back(t);
    }
    // the transition rule: each node takes the number of layers whose last
    // height is the ratio times the local tetrahedron size, the mean length
    // of its surface edges (the fill starts at the front's sizes)
    if(transition > 0)
      for(std::size_t i = 0; i < n; ++i) {
        const auto v = internal::Quasinormals::Viscous_surface<K>::vertex(stack.surface_vertex_of_node[i]);
        double length = 0;
        int edges = 0;
        for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
          length += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(v))));
          ++edges;
        }
        if(edges > 0)
          stack.node_layers[i] =
            L::layers_for_last_height(node_spec[i], transition * length / edges, stack.node_layers[i]);
      }
    L::ramp_node_layers(neighbors, stack.node_layers);
    stack.number_of_layers =
      n == 0 ? layers : *std::max_element(stack.node_layers.begin(), stack.node_layers.end());
    const int top = stack.number_of_layers;
    for(std::size_t i = 0; i < n; ++i)
      stack.nominal_thickness.push_back(L::stack_height(node_spec[i], stack.node_layers[i]));

    internal::run_phase(visitor, "thickness", [&] {
      stack.thickness = stack.nominal_thickness;
      for(std::size_t i = 0; i < n && !factors.empty(); ++i) {
        const double f = factors[stack.surface_vertex_of_node[i]];
        if(!(f > 0) || !std::isfinite(f))
          throw Input_error("inflate_layers: thickness_factors[" + std::to_string(stack.surface_vertex_of_node[i]) +
                            "] must be positive and finite, not " + std::to_string(f));
        stack.thickness[i] *= f;
      }
      if(!automatic)
        return;
      // the face criterion works on faces oriented out of the domain: (a, b, c) = reversed bottoms
      std::vector<std::array<std::size_t, 3>> faces;
      for(const auto& t : bottoms)
        faces.push_back({{t[0], t[2], t[1]}});
      L::limit_by_face_shrinking<K>(wall, stack.normals, faces, settings.min_layer_face_ratio, stack.thickness);
      L::limit_by_gap<K>(
        mesh, stack.surface_vertex_of_node, stack.normals, settings.gap_fraction,
        [&](std::size_t i, typename Classified_surface_mesh<K>::face_descriptor f) {
          const Patch_id p = surface.patch(f);
          const Junction_constraint& c = stack.junctions[i];
          if(c.kind == Junction_kind::surface && p == c.entity)
            return true;
          if(c.kind == Junction_kind::edge) {
            const auto& s = brep.edge(std::size_t(c.entity)).surfaces;
            if(p == s[0] || p == s[1])
              return true;
          }
          for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            if(std::size_t(v) == stack.surface_vertex_of_node[i])
              return true;
          return false;
        },
        stack.thickness);
      L::limit_gradient<K>(wall, neighbors, settings.max_thickness_gradient, stack.thickness);
    });

    internal::run_phase(visitor, "layers", [&] {
      // every column holds top + 1 points, its own top repeated above its layers (the collapse)
      const auto column = [&](std::size_t i) {
        std::vector<Point_3> points =
          L::make_column(brep, wall[i], stack.normals[i],
                         node_spec[i].first_layer_height * stack.thickness[i] / stack.nominal_thickness[i],
                         node_spec[i].growth_ratio, stack.node_layers[i], stack.junctions[i]);
        points.resize(std::size_t(top) + 1, points.back());
        return points;
      };
      std::vector<std::vector<Point_3>> columns;
      if(automatic) {
        columns = L::thin_invalid_columns<K>(wall, bottoms, node_faces, neighbors, settings.max_thickness_gradient,
                                             settings.thinning_factor, settings.max_thinning_rounds, column,
                                             stack.node_layers, stack.thickness);
      } else {
        columns.resize(n);
        for(std::size_t i = 0; i < n; ++i)
          columns[i] = column(i);
      }
      for(std::size_t i = 0; i < n; ++i)
        if(stack.thickness[i] < stack.nominal_thickness[i] * (factors.empty() ? 1 : factors[stack.surface_vertex_of_node[i]]))
          ++stack.number_of_thinned_nodes;
      // layer after layer, the nodes whose column reaches the layer; above its top a node keeps its top vertex
      auto& points = stack.mesh.points();
      bool uniform = true;
      for(std::size_t i = 0; i < n; ++i)
        uniform = uniform && stack.node_layers[i] == top;
      points.reserve(n * std::size_t(top + 1));
      if(!uniform)
        stack.vertex_of_node_layer.resize(n * std::size_t(top + 1));
      for(int k = 0; k <= top; ++k) {
        for(std::size_t i = 0; i < n; ++i) {
          if(uniform)
            points.push_back(columns[i][std::size_t(k)]);
          else if(k <= stack.node_layers[i]) {
            stack.vertex_of_node_layer[std::size_t(k) * n + i] = Vertex_index(points.size());
            points.push_back(columns[i][std::size_t(k)]);
          } else
            stack.vertex_of_node_layer[std::size_t(k) * n + i] = stack.vertex(i, k - 1);
        }
        if(k > 0)
          visitor.on_layer(k, top);
      }
    });
    internal::run_phase(visitor, "prisms",
                        [&] { L::build_prism_region(surface, field.is_viscous_patch, stack); });
    return stack;
  });
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INFLATE_LAYERS_H
