// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fill_with_tetrahedra(): fills the region bounded by a closed triangulated
// front with tetrahedra, keeping the front exactly (no point added on it, no
// face changed). The engine is in internal/Advancing_front/.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_FILL_WITH_TETRAHEDRA_H
#define CGAL_SEMISTRUCTURED_MESH_3_FILL_WITH_TETRAHEDRA_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Fill_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/Fill_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Advancing_front_mesher.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
///
/// Fills the region bounded by `front` with tetrahedra by an advancing front,
/// keeping `front` exactly: no point is added on it, no face of it is changed or
/// moved, so the tetrahedra conform to whatever lies on the other side (prism
/// tops, triangulated patches).
///
/// `front` lists triangles over `mesh.points()`, each oriented with its normal
/// (right-hand rule) pointing out of the region to fill, the convention of
/// `Hybrid_mesh_3` boundary faces. It may have several shells (a body inside a
/// far field: the far field's faces point outward, the body's into the body).
/// The new interior vertices and the tetrahedra (`Cell_region::interior`,
/// positively oriented) are appended to `mesh`; nothing else in `mesh` changes.
/// Boundary faces are not added: the caller knows their patches.
///
/// Every cell is valid by exact predicates: each candidate tetrahedron is
/// checked against the front with exact orientation and intersection tests,
/// and flips and smoothing keep every tetrahedron positive.
///
/// \tparam GT a \cgal kernel; `Exact_predicates_inexact_constructions_kernel` by default
///
/// \param mesh the mesh that holds the points of `front`, and receives the fill
/// \param front the closed, oriented, manifold, non-self-intersecting triangulation to fill
/// \param np an optional sequence of named parameters among the ones below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{sizing_growth_rate}
///     \cgalParamDescription{how fast the edge length may grow away from the front: the default
///                           sizing field is min over front vertices v of h_v + (rate - 1) |x - v|,
///                           h_v the mean front edge length at v}
///     \cgalParamType{`double` in (1, 3]}
///     \cgalParamDefault{1.25}
///   \cgalParamNEnd
///   \cgalParamNBegin{sizing_field}
///     \cgalParamDescription{a target edge length, which lowers the graded field where it is smaller}
///     \cgalParamType{a callable `double(const GT::Point_3&)` returning a positive length, such as a
///                    `Sizing_field<GT>` (bound to the B-rep if it has gradings, wakes or gaps)}
///     \cgalParamDefault{none: the graded field alone}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_retreat_rounds}
///     \cgalParamDescription{how many times to delete tetrahedra around stuck faces and advance again
///                           before giving up with a `Meshing_error`}
///     \cgalParamType{`int` >= 0}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_optimization_passes}
///     \cgalParamDescription{passes of flips (2-3, 3-2, 4-4) and smoothing of the interior vertices}
///     \cgalParamType{`int` >= 0}
///     \cgalParamDefault{3}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{hooks called during the fill (progress, phases, retreats);
///                           this is \cgal's `CGAL::parameters::visitor`}
///     \cgalParamType{a class with the member functions of `Fill_default_visitor`; pass
///                    `std::ref(v)` to keep its state}
///     \cgalParamDefault{`Fill_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Our parameters are in `CGAL::Semistructured_mesh_3::parameters` and nest:
/// `parameters::sizing_growth_rate(1.2, parameters::max_retreat_rounds(4))`; \cgal's
/// chain after them: `parameters::sizing_growth_rate(1.2).visitor(std::ref(v))`.
///
/// \returns a `Fill_report`: counts, closure effort, dihedral angles, time per phase.
///
/// \throws Input_error if `front` is empty, uses a vertex not in `mesh`, has a degenerate
///         face, is not closed, not manifold (at an edge or a vertex), not consistently
///         oriented, has two vertices at one point, intersects itself, or has a shell
///         oriented the wrong way; or if an option is out of range. The message names the
///         face, edge, vertex or option.
/// \throws Meshing_error if the front cannot be closed within `max_retreat_rounds`; the
///         message says where. The mesh is then left unchanged.
template <class GT, class NamedParameters = CGAL::parameters::Default_named_parameters>
Fill_report fill_with_tetrahedra(Hybrid_mesh_3<GT>& mesh, const std::vector<std::array<Vertex_index, 3>>& front,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Point_3 = typename GT::Point_3;

  internal::Fill_settings settings;
  settings.growth_rate = choose_parameter(get_parameter(np, internal_np::sizing_growth_rate), 1.25);
  settings.max_retreat_rounds = choose_parameter(get_parameter(np, internal_np::max_retreat_rounds), 8);
  settings.optimization_passes = choose_parameter(get_parameter(np, internal_np::number_of_optimization_passes), 3);
  if(!(settings.growth_rate > 1.0 && settings.growth_rate <= 3.0))
    throw Input_error("fill_with_tetrahedra: option sizing_growth_rate must lie in (1, 3], got " +
                      std::to_string(settings.growth_rate));
  if(settings.max_retreat_rounds < 0)
    throw Input_error("fill_with_tetrahedra: option max_retreat_rounds must be >= 0");
  if(settings.optimization_passes < 0)
    throw Input_error("fill_with_tetrahedra: option number_of_optimization_passes must be >= 0");

  std::function<double(const Point_3&)> user_sizing;
  using Sizing_parameter = std::decay_t<decltype(get_parameter(np, internal_np::sizing_field))>;
  if constexpr(!std::is_same<Sizing_parameter, CGAL::internal_np::Param_not_found>::value)
    user_sizing = get_parameter(np, internal_np::sizing_field);

  const std::size_t points_before = mesh.points().size(), tetrahedra_before = mesh.tetrahedra().size();
  auto run = [&](auto& visitor) {
    using Visitor = std::remove_reference_t<decltype(visitor)>;
    try {
      internal::Advancing_front_mesher<GT, Visitor> mesher(mesh, front, settings, user_sizing, visitor);
      return mesher.run();
    } catch(...) {
      mesh.points().erase(mesh.points().begin() + std::ptrdiff_t(points_before), mesh.points().end());
      mesh.tetrahedra().erase(mesh.tetrahedra().begin() + std::ptrdiff_t(tetrahedra_before), mesh.tetrahedra().end());
      throw;
    }
  };
  using Visitor_parameter = std::decay_t<decltype(get_parameter(np, CGAL::internal_np::visitor))>;
  if constexpr(std::is_same<Visitor_parameter, CGAL::internal_np::Param_not_found>::value) {
    Fill_default_visitor visitor;
    return run(visitor);
  } else {
    Visitor_parameter held = get_parameter(np, CGAL::internal_np::visitor); // a copy, or a std::ref
    return run(internal::Unwrap_reference<Visitor_parameter>::get(held));
  }
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_FILL_WITH_TETRAHEDRA_H
