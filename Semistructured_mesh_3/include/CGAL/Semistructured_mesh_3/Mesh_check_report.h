// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh_check_report: what `check_mesh()` found: the defects by kind, the
// warnings, and the quality report. Also the options of the check.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_MESH_CHECK_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_MESH_CHECK_REPORT_H

#include <CGAL/Semistructured_mesh_3/Quality_report.h>

#include <array>
#include <functional>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Check
/// The kinds of defects `check_mesh()` reports. Each one makes the mesh invalid.
enum class Defect_kind {
  index_out_of_range,         ///< a cell or boundary face refers to a vertex that does not exist
  repeated_vertex_in_cell,    ///< a cell or boundary face lists a vertex twice
  non_finite_coordinate,      ///< a vertex has a NaN or infinite coordinate
  inverted_cell,              ///< no admissible split of the cell has all its tetrahedra positive
  invalid_split,              ///< one admissible split of a pyramid or prism is positive, another is not
  nonconforming_face,         ///< a face shared wrongly: by more than two, with the same orientation,
                              ///< a quadrilateral against different quadrilaterals, or a triangle on half a quadrilateral
  open_face,                  ///< a cell face with no other cell and no boundary face on it (hanging face)
  open_boundary,              ///< a boundary edge not used by exactly two boundary faces
  untagged_boundary_face,     ///< a boundary face whose patch id is not a patch of the mesh
  orphan_boundary_face,       ///< a boundary face that is no face of any cell
  overlapping_cells,          ///< two cells that share no vertex intersect, or a cell meets a boundary face
                              ///< other than its own elsewhere than where they share vertices
  boundary_self_intersection, ///< two boundary faces intersect other than in their shared vertices or edge
  duplicate_vertex,           ///< two vertices have exactly the same coordinates
  unused_vertex,              ///< a vertex used by no cell
  volume_mismatch             ///< the cell volumes do not add up to the volume the boundary encloses
};

/// \ingroup PkgSemistructuredMesh3Check
/// Number of values of `Defect_kind`.
constexpr std::size_t number_of_defect_kinds = 15;

/// \ingroup PkgSemistructuredMesh3Check
/// The name of a defect kind, as spelled in the enumeration.
inline const char* to_string(Defect_kind kind)
{
  switch(kind) {
  case Defect_kind::index_out_of_range: return "index_out_of_range";
  case Defect_kind::repeated_vertex_in_cell: return "repeated_vertex_in_cell";
  case Defect_kind::non_finite_coordinate: return "non_finite_coordinate";
  case Defect_kind::inverted_cell: return "inverted_cell";
  case Defect_kind::invalid_split: return "invalid_split";
  case Defect_kind::nonconforming_face: return "nonconforming_face";
  case Defect_kind::open_face: return "open_face";
  case Defect_kind::open_boundary: return "open_boundary";
  case Defect_kind::untagged_boundary_face: return "untagged_boundary_face";
  case Defect_kind::orphan_boundary_face: return "orphan_boundary_face";
  case Defect_kind::overlapping_cells: return "overlapping_cells";
  case Defect_kind::boundary_self_intersection: return "boundary_self_intersection";
  case Defect_kind::duplicate_vertex: return "duplicate_vertex";
  case Defect_kind::unused_vertex: return "unused_vertex";
  case Defect_kind::volume_mismatch: return "volume_mismatch";
  }
  return "unknown_defect";
}

/// \ingroup PkgSemistructuredMesh3Check
/// One defect. The message names the cells, faces or vertices at fault by
/// type and index (`"prism 12"`, `"boundary triangle 3"`, `"vertex 7"`) and
/// lists their vertices.
struct Defect
{
  Defect_kind kind;
  std::string message;
};

/// \ingroup PkgSemistructuredMesh3Check
/// Options of `check_mesh()`.
struct Check_options
{
  /// Run the spatial-index checks: no cell across a foreign boundary face,
  /// no boundary self-intersection, no vertex-disjoint cells that meet.
  bool check_overlaps = true;
  /// Test every pair of cells that share no vertex even where the other
  /// checks pass. It cannot find a defect then (the cells of a mesh passing
  /// the other checks cover the domain exactly once: see the manual's check
  /// page), so by default it runs only on a mesh already found faulty, to
  /// name the overlapping cells.
  bool always_test_cell_pairs = false;
  /// Fill `Mesh_check_report::quality`.
  bool compute_quality = true;
  /// At most this many defects of each kind are listed in
  /// `Mesh_check_report::defects`; all of them are counted.
  std::size_t max_defects_listed = 20;
  /// Called after each phase of the check with its name and its time in
  /// seconds ("cells", "face conformity", "boundary", "overlaps", "vertices",
  /// "volume", "quality"), for progress lines; none if empty.
  std::function<void(const char*, double)> on_phase_end;
};

/// \ingroup PkgSemistructuredMesh3Check
/// The result of `check_mesh()`.
struct Mesh_check_report
{
  /// No defect of any kind.
  bool valid() const
  {
    for(std::size_t c : defect_counts)
      if(c != 0)
        return false;
    return true;
  }

  /// The number of defects of kind `kind` (listed or not).
  std::size_t count(Defect_kind kind) const { return defect_counts[std::size_t(kind)]; }

  /// The total number of defects.
  std::size_t number_of_defects() const
  {
    std::size_t n = 0;
    for(std::size_t c : defect_counts)
      n += c;
    return n;
  }

  /// The first `Check_options::max_defects_listed` defects of each kind.
  std::vector<Defect> defects;
  /// Remarks that do not make the mesh invalid, e.g. boundary faces oriented
  /// into the domain (a convention, not validity).
  std::vector<std::string> warnings;
  /// The quality figures (see `Check_options::compute_quality`).
  Quality_report quality;

  /// The number of defects of each kind, indexed by `Defect_kind`.
  std::array<std::size_t, number_of_defect_kinds> defect_counts{};
  /// The floating-point volume cross-check: the sum of the cell volumes and
  /// the volume enclosed by the boundary faces (divergence theorem).
  double cell_volume = 0;
  double boundary_volume = 0;
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_MESH_CHECK_REPORT_H
