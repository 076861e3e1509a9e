// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The description of a built-in geometry of the gallery: its name, its
// parameters with their defaults and ranges, its patches and which of them are
// viscous. Kept apart from `gallery.h` so that listing the cases (for a help
// text, say) does not pull in the geometry builders.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_GALLERY_CASE_H
#define CGAL_SEMISTRUCTURED_MESH_3_GALLERY_CASE_H

#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Gallery
/// A numeric parameter of a gallery case, given in a specification as
/// `NAME?parameter=value`. Whole-number parameters (counts, switches) refuse
/// fractional values.
struct Gallery_parameter
{
  std::string name;     ///< as written in a specification, e.g. `angle`
  double default_value; ///< used when the specification does not give it
  double min_value;     ///< smallest accepted value (inclusive)
  double max_value;     ///< largest accepted value (inclusive)
  std::string description; ///< one line, with the unit or meaning
};

/// \ingroup PkgSemistructuredMesh3Gallery
/// A built-in geometry: a closed, outward-oriented, tagged reference surface
/// built in code by `make_gallery_surface()`.
struct Gallery_case
{
  std::string name;        ///< e.g. `box_cylinder`
  std::string description; ///< one paragraph: what it is, where it comes from
  std::vector<Gallery_parameter> parameters;
  /// The patches the paper inflates (prism layers), by default.
  std::vector<std::string> viscous_patches;
  /// The patch names of the surface made with the default parameters, in id
  /// order. A parameter may change them (documented with the parameter, e.g.
  /// `half=1` turns a side into `symmetry`).
  std::vector<std::string> patch_names;
  /// Sizing fit for the default parameters, where the size and first layer
  /// height derived from the bounding box do not fit (a model whose parts are
  /// much smaller than the box around them). `ssmesh` uses it unless told
  /// otherwise; 0 or empty: the derived default.
  double edge_length = 0;
  std::map<std::string, double> patch_edge_lengths; ///< by patch name
  double first_layer_height = 0;
  /// The layers' growth ratio fit for the case (0: the default).
  double growth_ratio = 0;
  /// Sizing parts the case carries (see `Sizing_field`): refinement regions
  /// in the syntax of `ssmesh mesh --refine` (e.g. `box:0,-1,0,5,1,0.2:0.07`),
  /// and a grading ratio from `grading_from` (empty: the viscous patches;
  /// 0: no grading). `ssmesh` uses them unless told otherwise.
  std::vector<std::string> refinements;
  double grading_ratio = 0;
  std::vector<std::string> grading_from;
  /// Cells across a gap (see `Sizing_field::gap_cells`); negative: the default.
  double gap_cells = -1;
  /// What the parameter `merged=1` does: patches of one kind (the side or
  /// symmetry faces, the far field, the inflow faces) become one patch, as a
  /// CFD user names boundary conditions. Patch name -> merged patch name; the
  /// patches not listed keep their name. The viscous patches are not merged.
  std::map<std::string, std::string> merged_by_kind;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_GALLERY_CASE_H
