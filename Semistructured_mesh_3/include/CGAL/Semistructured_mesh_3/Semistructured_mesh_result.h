// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Semistructured_mesh_result: what make_semistructured_mesh_3() returns: the
// finished mesh and the report of every stage.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SEMISTRUCTURED_MESH_RESULT_H
#define CGAL_SEMISTRUCTURED_MESH_3_SEMISTRUCTURED_MESH_RESULT_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Exact_geometry_report.h>
#include <CGAL/Semistructured_mesh_3/Fill_report.h>
#include <CGAL/Semistructured_mesh_3/Mesh_check_report.h>
#include <CGAL/Semistructured_mesh_3/Patch_retriangulation_report.h>
#include <CGAL/Semistructured_mesh_3/Prism_layer_report.h>

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// The time one stage of `make_semistructured_mesh_3()` took.
struct Stage_time
{
  std::string stage; ///< as passed to `Semistructured_mesh_default_visitor::on_stage_begin()`
  double seconds = 0;
};

/// \ingroup PkgSemistructuredMesh3Ref
/// The result of `make_semistructured_mesh_3()`.
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
struct Semistructured_mesh_result
{
  /// The finished mesh: valid by `check_mesh()`, every boundary face on its input patch.
  Hybrid_mesh_3<GeomTraits> mesh;

  /// \name Surface
  /// @{
  std::size_t number_of_surface_triangles = 0;
  std::size_t number_of_surface_vertices = 0;
  /// The nodes moved from the tessellation onto the exact CAD geometry (CAD input only).
  Exact_geometry_report exact_geometry;
  /// @}

  /// \name Sizing
  /// @{
  /// What the sizing field was expected to make, estimated before meshing (see `Sizing_field`).
  double estimated_surface_triangles = 0;
  double estimated_cells = 0;
  /// The gap part: the surface samples where it lowered the size, and the smallest size it asked for
  /// (infinite if none).
  std::size_t gap_refinements = 0;
  double smallest_gap_size = std::numeric_limits<double>::infinity();
  /// The ratio of the last layer's height to the mean edge length of the tetrahedron on the top face
  /// above it, over the top faces that have both (all 0 without layers).
  struct Transition
  {
    std::size_t count = 0;
    double min = 0, mean = 0, max = 0;
  } layer_transition;
  /// @}

  /// \name Layers
  /// @{
  std::vector<std::string> viscous_patches; ///< empty for a mesh of tetrahedra alone
  int number_of_layers = 0; ///< the largest number of layers of a node (each patch's in `layers.patches`)
  std::size_t number_of_layer_nodes = 0;
  std::size_t number_of_thinned_nodes = 0;
  std::size_t number_of_wall_faces = 0;       ///< faces of the surface mesh on the viscous patches
  std::size_t number_of_complete_columns = 0; ///< wall faces with all their layers of prisms
  /// Faces of patches that are not inflated carrying the layers past a flat junction (see `inflate_layers()`).
  std::size_t number_of_apron_faces = 0;
  /// The fraction of the viscous wall faces with their full column of prisms (1 with no viscous patch).
  double coverage() const
  {
    return number_of_wall_faces == 0 ? 1.0 : double(number_of_complete_columns) / double(number_of_wall_faces);
  }
  /// The prism checks and removal (`remove_invalid_prisms()`): cells kept, collapsed, removed and why.
  Prism_layer_report layers;
  /// @}

  /// The patches re-triangulated to conform to the layers.
  std::vector<Patch_retriangulation_report> retriangulated_patches;
  /// The interior fill.
  Fill_report fill;
  /// The check of the finished mesh (with its quality report).
  Mesh_check_report check;
  /// Time per stage, in the order they ran.
  std::vector<Stage_time> stage_times;
  double total_seconds() const
  {
    double total = 0;
    for(const Stage_time& s : stage_times)
      total += s.seconds;
    return total;
  }
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SEMISTRUCTURED_MESH_RESULT_H
