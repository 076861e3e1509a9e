// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The driver of make_semistructured_mesh_3(): the stages of the manual's pipeline page in
// order, each with the caller's named parameters, and the assembly of their
// results into one Hybrid_mesh_3.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_RUN_PIPELINE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_RUN_PIPELINE_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Semistructured_mesh_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Semistructured_mesh_result.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/fill_with_tetrahedra.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/interior_front.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_stack/viscous_patch_flags.h>
#include <CGAL/Semistructured_mesh_3/internal/Pipeline/check_boundary_patches.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/sizing_parameters.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>
#include <CGAL/Semistructured_mesh_3/retriangulate_patches.h>
#include <CGAL/Semistructured_mesh_3/snap_to_exact_geometry.h>
#include <CGAL/Semistructured_mesh_3/split_into_tetrahedra.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Pipeline {

// The first defects of a report, for a message.
inline std::string first_defects(const Mesh_check_report& report, std::size_t count = 3)
{
  std::string text;
  for(std::size_t i = 0; i < report.defects.size() && i < count; ++i)
    text += std::string(i == 0 ? "" : "; ") + to_string(report.defects[i].kind) + ": " + report.defects[i].message;
  return text;
}

/// The ratio of the last layer's height to the mean edge length of the
/// tetrahedron on each top face (the jump a solver sees at the layers' outer
/// edge): `tops` are the top faces, the fill's tetrahedra those from
/// `first_tetrahedron` on.
template <class K>
typename Semistructured_mesh_result<K>::Transition
layer_transition(const Hybrid_mesh_3<K>& mesh, const std::vector<std::array<Vertex_index, 3>>& tops,
                 std::size_t first_tetrahedron)
{
  typename Semistructured_mesh_result<K>::Transition t;
  const auto distance = [&](Vertex_index a, Vertex_index b) {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(a), mesh.point(b))));
  };
  // each top vertex: the height of the highest prism standing under it
  const std::size_t n = mesh.number_of_vertices();
  std::vector<int> last_layer(n, 0);
  std::vector<double> last_height(n, 0.0);
  std::vector<char> has_height(n, 0);
  for(const auto& prism : mesh.prisms())
    for(int k = 0; k < 3; ++k) {
      const Vertex_index top = prism.vertices[std::size_t(k + 3)];
      if(!has_height[top] || prism.layer >= last_layer[top]) {
        has_height[top] = 1;
        last_layer[top] = prism.layer;
        last_height[top] = distance(top, prism.vertices[std::size_t(k)]);
      }
    }
  // The top faces, sorted by their sorted vertices; each gets the mean edge length of
  // the first of the fill's tetrahedra on it. Only a face on three top vertices can be one.
  std::vector<char> on_top(n, 0);
  std::vector<std::pair<std::array<Vertex_index, 3>, std::size_t>> keys;
  keys.reserve(tops.size());
  for(std::size_t i = 0; i < tops.size(); ++i) {
    std::array<Vertex_index, 3> face = tops[i];
    std::sort(face.begin(), face.end());
    keys.emplace_back(face, i);
    for(Vertex_index v : face)
      on_top[v] = 1;
  }
  std::sort(keys.begin(), keys.end());
  std::vector<double> tetrahedron_size(tops.size(), -1.0); // -1: no tetrahedron on it
  const auto& tetrahedra = mesh.tetrahedra();
  for(std::size_t c = first_tetrahedron; c < tetrahedra.size(); ++c) {
    const auto& v = tetrahedra[c].vertices;
    if(int(on_top[v[0]]) + int(on_top[v[1]]) + int(on_top[v[2]]) + int(on_top[v[3]]) < 3)
      continue;
    double size = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        size += distance(v[std::size_t(i)], v[std::size_t(j)]) / 6;
    for(int skip = 0; skip < 4; ++skip) {
      std::array<Vertex_index, 3> face;
      std::size_t m = 0;
      for(int i = 0; i < 4; ++i)
        if(i != skip)
          face[m++] = v[std::size_t(i)];
      if(!on_top[face[0]] || !on_top[face[1]] || !on_top[face[2]])
        continue;
      std::sort(face.begin(), face.end());
      for(auto it = std::lower_bound(keys.begin(), keys.end(), std::make_pair(face, std::size_t(0)));
          it != keys.end() && it->first == face; ++it)
        if(tetrahedron_size[it->second] < 0)
          tetrahedron_size[it->second] = size;
    }
  }
  double sum = 0;
  for(std::size_t i = 0; i < tops.size(); ++i) {
    if(tetrahedron_size[i] < 0)
      continue;
    double height = 0;
    int found = 0;
    for(Vertex_index v : tops[i])
      if(has_height[v]) {
        height += last_height[v];
        ++found;
      }
    if(found == 0)
      continue;
    const double ratio = height / found / tetrahedron_size[i];
    t.min = t.count == 0 ? ratio : (std::min)(t.min, ratio);
    t.max = t.count == 0 ? ratio : (std::max)(t.max, ratio);
    sum += ratio;
    ++t.count;
  }
  t.mean = t.count > 0 ? sum / double(t.count) : 0;
  return t;
}

template <class K, class NamedParameters>
Semistructured_mesh_result<K> run_pipeline(const Brep<K>& brep, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  Semistructured_mesh_result<K> result;
  result.viscous_patches = choose_parameter(get_parameter(np, internal_np::viscous_patches), std::vector<std::string>());
  const int layers = choose_parameter(get_parameter(np, internal_np::number_of_layers), Layer_defaults::number_of_layers);
  const bool tetrahedra_only = choose_parameter(get_parameter(np, internal_np::tetrahedra_only), false);
  if(layers < 0 || layers > 1000)
    throw Input_error("make_semistructured_mesh_3: number_of_layers must lie in [0, 1000], not " +
                      std::to_string(layers));
  std::vector<std::string> patch_names;
  for(const auto& s : brep.surfaces())
    patch_names.push_back(s.name);
  const std::vector<bool> is_viscous =
    viscous_patch_flags(patch_names, result.viscous_patches, "make_semistructured_mesh_3"); // refuses unknown names
  const bool with_layers = !result.viscous_patches.empty() && layers > 0;
  if(with_layers) {
    // the layer options are checked before the surface is meshed, so a typo fails fast
    Layer_spec spec;
    spec.first_layer_height =
      choose_parameter(get_parameter(np, internal_np::first_layer_height),
                       Layer_defaults::first_layer_height_fraction * brep.bbox_diagonal());
    spec.growth_ratio = choose_parameter(get_parameter(np, internal_np::growth_ratio), Layer_defaults::growth_ratio);
    Layer_inflation::check_layer_spec(spec, "");
    const auto per_patch =
      choose_parameter(get_parameter(np, internal_np::patch_layer_specs), std::map<std::string, Layer_spec>());
    for(const auto& [name, patch_spec] : per_patch) {
      if(std::find(result.viscous_patches.begin(), result.viscous_patches.end(), name) ==
         result.viscous_patches.end())
        throw Input_error("make_semistructured_mesh_3: patch_layer_specs names the patch '" + name +
                          "', which is not viscous");
      Layer_spec filled = patch_spec;
      if(filled.first_layer_height == 0)
        filled.first_layer_height = spec.first_layer_height;
      if(filled.growth_ratio == 0)
        filled.growth_ratio = spec.growth_ratio;
      Layer_inflation::check_layer_spec(filled, " of patch '" + name + "'");
    }
  }
  if(!with_layers)
    result.viscous_patches.clear();
  result.number_of_layers = with_layers ? layers : 0;

  // One sizing field for every stage (see the user manual, "Sizing"): the
  // surface, the layers' outer edge and the fill; the gaps counted are those
  // between viscous patches.
  const Semistructured_mesh_3::Sizing_field<K> field =
    sizing_field_of(brep, np, result.viscous_patches, "make_semistructured_mesh_3");
  {
    const Sizing_estimate estimate = estimate_sizing(brep, field);
    double viscous_area = 0, area = 0;
    for(std::size_t i = 0; i < brep.surfaces().size(); ++i) {
      area += brep.surfaces()[i].area;
      viscous_area += with_layers && is_viscous[i] ? brep.surfaces()[i].area : 0;
    }
    const double prisms = area > 0 ? result.number_of_layers * estimate.surface_triangles * viscous_area / area : 0;
    result.estimated_surface_triangles = estimate.surface_triangles;
    result.estimated_cells = estimate.cells(prisms);
    result.gap_refinements = field.number_of_gap_refinements();
    result.smallest_gap_size = field.smallest_gap_size();
    check_cell_budget(estimate, prisms, choose_parameter(get_parameter(np, internal_np::max_cells), 5e7),
                      "make_semistructured_mesh_3");
  }
  // the fill aims at the field (its own grading from the front lowers it there)
  const auto fill = [&](Hybrid_mesh_3<K>& mesh, const std::vector<std::array<Vertex_index, 3>>& front) {
    return fill_with_tetrahedra(
      mesh, front,
      parameters::sizing_field(
        std::function<double(const typename K::Point_3&)>([&field](const typename K::Point_3& p) { return field(p); }),
        np));
  };

  return with_visitor<Semistructured_mesh_default_visitor>(np, [&](auto& visitor) {
    const auto stage = [&](const char* name, auto&& step) {
      visitor.on_stage_begin(name);
      const auto start = std::chrono::steady_clock::now();
      step();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      result.stage_times.push_back({name, seconds});
      visitor.on_stage_end(name, seconds);
    };

    Classified_surface_mesh<K> surface;
    stage("surface", [&] {
      surface =
        mesh_surface(brep, parameters::sizing_field(field, parameters::viscous_patches(result.viscous_patches, np)));
      result.exact_geometry = snap_to_exact_geometry(brep, surface); // CAD input: nodes onto the CAD surfaces
    });
    result.number_of_surface_triangles = surface.number_of_faces();
    result.number_of_surface_vertices = surface.number_of_vertices();
    // each patch with its area, which the finished mesh must have on its boundary too
    std::vector<std::pair<std::string, double>> patch_areas;
    for(const std::string& name : surface.patch_names())
      patch_areas.emplace_back(name, 0.);
    for(auto f : surface.mesh().faces())
      if(surface.patch(f) >= 0 && std::size_t(surface.patch(f)) < patch_areas.size())
        patch_areas[std::size_t(surface.patch(f))].second +=
          CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, surface.mesh()));
    Hybrid_mesh_3<K>& mesh = result.mesh;

    if(!with_layers) {
      // tetrahedra alone: the surface mesh is the front
      std::vector<std::array<Vertex_index, 3>> front;
      stage("front", [&] { front = surface_front(surface, mesh); });
      stage("fill", [&] { result.fill = fill(mesh, front); });
    } else {
      Layer_stack<K> stack;
      stage("layers", [&] {
        stack = inflate_layers(brep, surface, result.viscous_patches, parameters::sizing_field(field, np));
      });
      result.number_of_layers = stack.number_of_layers; // the largest, with per-patch numbers
      result.number_of_layer_nodes = stack.number_of_nodes();
      result.number_of_thinned_nodes = stack.number_of_thinned_nodes;
      result.number_of_wall_faces = stack.surface_face_of_column.size() - stack.number_of_apron_faces;
      result.number_of_apron_faces = stack.number_of_apron_faces;
      stage("prism checks", [&] { result.layers = remove_invalid_prisms(stack, brep, surface, np); });
      result.number_of_complete_columns = result.layers.total().faces_with_all_layers;
      // a viscous patch stands under layer cells or is a bare wall: with neither, it was lost
      for(const std::string& name : result.viscous_patches) {
        std::size_t wall_faces = 0;
        for(const auto& p : result.layers.patches)
          if(p.name == name)
            wall_faces += p.wall_faces;
        if(wall_faces == 0)
          throw Meshing_error("the viscous patch '" + name +
                              "' has no wall face: no layer cell stands on it and no bare wall triangle is left of it");
      }

      Patch_triangles plain;
      stage("patches", [&] { plain = retriangulate_patches(brep, surface, result.viscous_patches, stack, result.layers); });
      result.retriangulated_patches = plain.reports;

      std::vector<std::array<Vertex_index, 3>> front;
      stage("front", [&] { front = interior_front(stack, plain, surface.patch_names()); });
      mesh = std::move(stack.mesh);
      const std::size_t tetrahedra_before_fill = mesh.tetrahedra().size();
      stage("fill", [&] { result.fill = fill(mesh, front); });
      result.layer_transition = layer_transition(mesh, stack.top_triangles, tetrahedra_before_fill);
      // the tops are inside now; the patches that are not inflated get their triangles
      replace_layer_tops(mesh, stack.top_patch, plain);
    }

    if(tetrahedra_only)
      stage("split", [&] { mesh = split_into_tetrahedra(mesh); });
    stage("check", [&] {
      Check_options check_options;
      check_options.on_phase_end = [&visitor](const char* phase, double seconds) {
        visitor.on_phase_begin(phase);
        visitor.on_phase_end(phase, seconds);
      };
      result.check = check_mesh(mesh, check_options);
      if(!result.check.valid())
        throw Meshing_error("the finished mesh is not valid (" + std::to_string(result.check.number_of_defects()) +
                            " defects): " + first_defects(result.check));
      check_boundary_patches(mesh, patch_areas);
    });
    return std::move(result);
  });
}

} // namespace Pipeline
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PIPELINE_RUN_PIPELINE_H
