// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// remove_invalid_prisms(): the exact checks of the prism layers and the
// removal of the cells that fail them (stage 3 of the manual's pipeline page, the
// paper's "fallback position", section III and Fig. 6).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_REMOVE_INVALID_PRISMS_H
#define CGAL_SEMISTRUCTURED_MESH_3_REMOVE_INVALID_PRISMS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_inflation_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Prism_layer_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/Prism_layer_cleaner.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
///
/// Checks every cell of the layers of `stack` (made by `inflate_layers()` on
/// `brep` and `surface`) exactly, removes the cells that fail and those the
/// options ask to go with them, and collapses the exposed quadrilaterals, so
/// that every cell left is valid and the layers cross nothing.
///
/// The checks, in front order (layer 1 of all columns, then layer 2, ...):
/// - every tetrahedron of every admissible split of the cell is positive
///   (`CGAL::orientation`, as `check_mesh()` judges cells);
/// - the quality bounds below hold (measured in doubles), the skewness of
///   its faces among them;
/// - the cell does not cross any face of `surface` (every patch, inflated or
///   not) nor any cell accepted before it; two cells of one layer that cross
///   each other both fail. Candidates come from a spatial index; each pair is
///   decided with exact predicates on the tetrahedra of a split that agrees
///   on every shared quadrilateral, shared vertices and edges being legal
///   contacts. A column that slides on a patch lies on its reference surface,
///   not on its triangles: its vertices above the wall are left out of the
///   test against that patch's faces.
///
/// Each node starts at its own number of layers (`Layer_stack::node_layers`:
/// with per-patch numbers of layers the stack is already collapsed where
/// they differ, and those cells are checked as the others).
///
/// A failing cell goes with every cell above it in its column; the tags then
/// grow by `neighbour_rings` rings of columns through their nodes; each node
/// comes down to the lowest layer its columns keep; the vertical edges above
/// a node's height collapse into its top vertex (Fig. 6c), so the cells of a
/// column under a step become pyramids and tetrahedra, and the front is the
/// tops of the columns (the triangles of their nodes at their heights), never
/// an exposed quadrilateral. The front is stepped (Fig. 6b) only where it
/// must be: where the top of a column would turn from its wall face by more
/// than `max_prism_twist_angle`, its highest nodes come down a layer, and no
/// node stands more than `max_layer_step` layers above a neighbour. The
/// cells are checked again and the rounds go on until all pass (heights only
/// decrease).
///
/// After the call:
/// - `stack.mesh` holds the valid layer cells (prisms, pyramids and
///   tetrahedra, region `Cell_region::boundary_layer`, `layer` 1 at the wall)
///   and the closed boundary of their region: the wall triangles under the
///   columns that keep a cell (on their wall patch), the side faces on the
///   patches the layers slide on (on that patch) or on the rim, and the top
///   of every column (its nodes at their heights) on `stack.top_patch`. It
///   passes `check_mesh()`. Its vertices are renumbered (the vertices no
///   cell uses are dropped): `Prism_layer_report::new_vertex_index` maps the
///   uniform numbering `layer * stack.number_of_nodes() + node` (that of
///   `stack.vertex(node, layer)` where every node has all the layers) to the
///   new one;
/// - `stack.top_triangles` are the top faces, oriented out of the layer
///   region, all triangles: with the wall faces of the columns left with no
///   cell (`Prism_layer_report::removed_columns`, not in `stack.mesh`) and
///   the faces of the patches not inflated, they close the interior front.
///   The top faces form a surface with the topology of the wall (a column
///   left with no cell has its wall face in its place).
///
/// \param stack the layers of `inflate_layers()`, changed in place
/// \param brep the B-rep the surface mesh was made on
/// \param surface the surface mesh the layers were inflated on
/// \param np an optional sequence of named parameters among the ones below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{max_prism_twist_angle}
///     \cgalParamDescription{the largest angle, in degrees, between the normals of a prism's bottom and top;
///                            also between a column's wall face and its top where the front steps}
///     \cgalParamType{`double`} \cgalParamDefault{60}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_prism_skew_angle}
///     \cgalParamDescription{the largest angle, in degrees, between a prism's vertical edge and its bottom's normal}
///     \cgalParamType{`double`} \cgalParamDefault{80}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_prism_aspect_ratio}
///     \cgalParamDescription{the largest ratio of a prism's longest edge to its shortest}
///     \cgalParamType{`double`} \cgalParamDefault{1e5}
///   \cgalParamNEnd
///   \cgalParamNBegin{min_split_dihedral_angle}
///     \cgalParamDescription{the least dihedral angle, in degrees, of the tetrahedra of a cell's admissible splits}
///     \cgalParamType{`double`} \cgalParamDefault{0 (no bound)}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_face_skewness}
///     \cgalParamDescription{the largest skewness, OpenFOAM's measure, of a face two layer cells share or of a
///                            side face on a patch the layers slide on (checkMesh fails a mesh above 4); a skew
///                            face fails its cells, which geometry forces in sharp concave corners (below about
///                            64 degrees) and where a patch continues the wall flat}
///     \cgalParamType{`double`} \cgalParamDefault{3.9}
///   \cgalParamNEnd
///   \cgalParamNBegin{tetrahedra_only}
///     \cgalParamDescription{the cells will be split into tetrahedra (`split_into_tetrahedra()`): a side face on
///                            a patch is judged by the worst skewness its triangles can take in any split}
///     \cgalParamType{`bool`} \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{neighbour_rings}
///     \cgalParamDescription{rings of columns removed around a failing cell, from its layer up (>= 0)}
///     \cgalParamType{`int`} \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_layer_step}
///     \cgalParamDescription{the most layers a node may stand above a neighbour (>= 1; 1 steps the front
///                            everywhere, as the paper does)}
///     \cgalParamType{`int`} \cgalParamDefault{the number of layers (no limit but the tilt of the tops)}
///   \cgalParamNEnd
///   \cgalParamNBegin{min_thinning_fraction}
///     \cgalParamDescription{where the top of a column turns more than `max_prism_twist_angle` from its wall
///                            face (next to a column that lost layers), its highest nodes are first thinned (the
///                            whole column pulled towards the wall, every layer kept) down to this fraction of
///                            their thickness, and only then lose a layer; 1 never thins, in (0, 1]}
///     \cgalParamType{`double`} \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{parallel_prism_checks}
///     \cgalParamDescription{check the cells of a layer on all cores (with TBB; the result is the same)}
///     \cgalParamType{`bool`} \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress hooks (\cgal's `CGAL::parameters::visitor`): after each round of
///       checks, `on_phase_begin` and `on_phase_end` with a line that says what it found ("round 2: 224448
///       cells, 12 columns cut") and its time}
///     \cgalParamType{a class with the member functions of `Layer_inflation_default_visitor`}
///     \cgalParamDefault{`Layer_inflation_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the report: per viscous patch, the prisms kept, collapsed and
///          removed by reason, the coverage, the thickness reached and the
///          worst quality (`print_report()` prints it).
/// \throws Input_error for an option out of range, or a stack that is not
///         as `inflate_layers()` made it on `surface`.
template <class GT, class NamedParameters = CGAL::parameters::Default_named_parameters>
Prism_layer_report remove_invalid_prisms(Layer_stack<GT>& stack, const Brep<GT>& brep,
                                         const Classified_surface_mesh<GT>& surface,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::Prism_checks::Removal_settings settings;
  auto& b = settings.bounds;
  b.max_twist_angle = choose_parameter(get_parameter(np, internal_np::max_prism_twist_angle), 60.0);
  b.max_skew_angle = choose_parameter(get_parameter(np, internal_np::max_prism_skew_angle), 80.0);
  b.max_aspect_ratio = choose_parameter(get_parameter(np, internal_np::max_prism_aspect_ratio), 1e5);
  b.min_split_dihedral_angle = choose_parameter(get_parameter(np, internal_np::min_split_dihedral_angle), 0.0);
  settings.neighbour_rings = choose_parameter(get_parameter(np, internal_np::neighbour_rings), 0);
  settings.max_layer_step = choose_parameter(get_parameter(np, internal_np::max_layer_step),
                                             (std::max)(1, (std::min)(stack.number_of_layers, 1000)));
  settings.max_face_skewness = choose_parameter(get_parameter(np, internal_np::max_face_skewness), 3.9);
  settings.split_into_tetrahedra = choose_parameter(get_parameter(np, internal_np::tetrahedra_only), false);
  settings.parallel = choose_parameter(get_parameter(np, internal_np::parallel_prism_checks), true);
  settings.min_thinning = choose_parameter(get_parameter(np, internal_np::min_thinning_fraction), 0.3);
  const auto check_range = [](const char* name, double value, double low, double high) {
    if(!(value >= low && value <= high))
      throw Input_error(std::string("remove_invalid_prisms: ") + name + " must lie in [" + std::to_string(low) + ", " +
                        std::to_string(high) + "], not " + std::to_string(value));
  };
  check_range("max_prism_twist_angle", b.max_twist_angle, 0, 180);
  check_range("max_prism_skew_angle", b.max_skew_angle, 0, 180);
  check_range("max_prism_aspect_ratio", b.max_aspect_ratio, 1, std::numeric_limits<double>::max());
  check_range("min_split_dihedral_angle", b.min_split_dihedral_angle, 0, 70);
  check_range("neighbour_rings", settings.neighbour_rings, 0, 1000);
  check_range("max_layer_step", settings.max_layer_step, 1, 1000);
  check_range("max_face_skewness", settings.max_face_skewness, 0.1, std::numeric_limits<double>::max());
  if(!(settings.min_thinning > 0 && settings.min_thinning <= 1))
    throw Input_error("remove_invalid_prisms: min_thinning_fraction must lie in (0, 1], not " +
                      std::to_string(settings.min_thinning));
  if(stack.surface_face_of_column.empty()) {
    Prism_layer_report empty;
    empty.number_of_layers = stack.number_of_layers;
    return empty;
  }
  return internal::with_visitor<Layer_inflation_default_visitor>(np, [&](auto& visitor) {
    return internal::Prism_checks::Prism_layer_cleaner<GT>(stack, brep, surface, settings).run(visitor);
  });
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_REMOVE_INVALID_PRISMS_H
