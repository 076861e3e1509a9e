// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// check_mesh(): the independent, exact validator of a Hybrid_mesh_3, and its
// quality report. Every stage's tests, the writers and the command-line
// program judge meshes with it.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_CHECK_MESH_H
#define CGAL_SEMISTRUCTURED_MESH_3_CHECK_MESH_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Mesh_check_report.h>
#include <CGAL/Semistructured_mesh_3/Quality_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Boundary_closure.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Boundary_self_intersection.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Cell_validity.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Defect_collector.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Element_indices.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Enclosed_volume.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Face_conformity.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Mesh_quality.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Overlap_check.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Report_printing.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Vertex_checks.h>

#include <array>
#include <chrono>
#include <ostream>

namespace CGAL {
namespace Semistructured_mesh_3 {

// Why the exact checks imply that the cells cover the domain exactly once,
// and why the volume sum is only a cross-check (a degree argument).
//
// Take each cell as the union of the tetrahedra of a positive split, and let
// m(x) count the cells containing a point x that lies on no face. A positive
// cell's outward boundary winds once around its inner points and zero times
// around the others. Add these boundaries over all cells, as 2-chains: every
// interior face appears twice with opposite orientations and cancels
// (conformity), and what is left is exactly the boundary faces, each lying on
// one cell face (no open face, no orphan face). So m(x) = w(x), the winding
// number of the boundary surface about x: the degree of the map from the cells
// to space. (A shared quadrilateral cancels whichever diagonal it is cut
// along, since every admissible split of each cell is positive.)
//
// w is 0 far away, and it changes only across boundary faces, by one: with
// each face oriented like its cell's face, w is one larger on the cell's side.
// Now suppose w >= 2 somewhere and take a region where w is largest. Every
// boundary face bounding it has the region on its cell's side and w >= 1 on
// the other side; so some other cell covers points just beyond that face,
// and meets the face in its relative interior. The second overlap test
// (internal/Overlap_check.h) rules exactly this out: no cell meets a boundary
// face other than its own except in the vertices, edge or face they share.
// Hence m = w is 0 or 1: every point of the domain is in exactly one cell.
// The boundary self-intersection test and the test of vertex-disjoint cells
// are then independent confirmations (a boundary crossing itself, or two
// overlapping cells, also shows up as a cell meeting a foreign boundary face
// or as a face defect), not links of the argument. The test of vertex-disjoint
// cells, two thirds of the check's time on a layered mesh, therefore runs
// only where another test has found a defect, to name the overlapping cells
// (Check_options::always_test_cell_pairs runs it anyway; the tests check on
// hundreds of broken meshes that it never changes the verdict).
//
// The volume sum adds nothing exact: with conforming faces the sum of the cell
// volumes equals the boundary's divergence integral identically (the same
// triangles, cancelling), and a doubly covered region would count twice on
// both sides. It is kept as a floating-point cross-check of the bookkeeping
// (see internal/Enclosed_volume.h for its tolerance).

/// \ingroup PkgSemistructuredMesh3Ref
/// True if the cell of `N` vertices (4 tetrahedron, 5 pyramid, 6 prism, in
/// the vertex order of `Hybrid_mesh_3`) at the points `p` is valid as
/// `check_mesh()` judges a cell: every tetrahedron of every admissible split
/// positive (`CGAL::orientation`, exact).
template <int N, class GT = Exact_predicates_inexact_constructions_kernel>
bool is_valid_cell(const std::array<const typename GT::Point_3*, N>& p, const GT& gt = GT())
{
  return internal::classify_cell<N>(p, gt).validity == internal::Cell_validity::valid;
}

/// \ingroup PkgSemistructuredMesh3Check
///
/// Checks `mesh` exactly and measures its quality. Every yes/no decision is an
/// exact filtered predicate of `GT` (`orientation`, `coplanar_orientation`,
/// `do_intersect`); the quality figures are doubles.
///
/// The checks, each reporting its own `Defect_kind`:
/// - every cell and boundary face refers to existing vertices, none twice;
///   every vertex has finite coordinates (elements failing this are left out
///   of the later checks);
/// - every tetrahedron is positive (`CGAL::orientation == POSITIVE`); a pyramid
///   or prism is valid only if every tetrahedron of every admissible split is
///   positive (pyramid: both base diagonals; prism: the 6 admissible choices of
///   diagonals of its quadrilaterals, 3 tetrahedra each). `inverted_cell` if no
///   admissible split is all positive, `invalid_split` if one is and another
///   is not;
/// - every cell face is shared by exactly two cells in opposite orientations
///   (a triangle with a triangle, a quadrilateral with the same quadrilateral
///   reversed), or by one cell and one boundary face; a triangle on three
///   vertices of a quadrilateral is `nonconforming_face`, an unpaired cell face
///   `open_face`, a boundary face on no cell `orphan_boundary_face`;
/// - every boundary edge is used by exactly two boundary faces, and every
///   boundary face names a patch of the mesh;
/// - if `options.check_overlaps` (candidates from `CGAL::box_intersection_d`,
///   then exact tests): no cell meets a boundary face, other than the cell the
///   face lies on, except where they share vertices; cells that share no
///   vertex do not intersect (both `overlapping_cells`; the second test cannot
///   fail on a mesh that passes all the others, so it runs only where another
///   defect was found, to name the cells, or with
///   `options.always_test_cell_pairs`); the boundary does not
///   intersect itself (faces sharing vertices or an edge touch there legally;
///   a quadrilateral is taken as its two triangles on the diagonal 0-2);
/// - no two vertices have exactly the same coordinates; every vertex is used
///   by a cell;
/// - the cell volumes add up to the volume the boundary encloses, up to a
///   relative floating-point tolerance of 1e-9 (a cross-check).
///
/// Boundary faces oriented into the domain, or boundary edges used twice in
/// the same direction, are warnings: orientation is a convention of the
/// writers, not a matter of validity.
///
/// The function never throws on a bad mesh; it reports it.
template <class GT>
Mesh_check_report check_mesh(const Hybrid_mesh_3<GT>& mesh, const Check_options& options = Check_options())
{
  Mesh_check_report report;
  internal::Defect_collector defects(report, options.max_defects_listed);
  auto phase_start = std::chrono::steady_clock::now();
  const auto phase_end = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    if(options.on_phase_end)
      options.on_phase_end(name, std::chrono::duration<double>(now - phase_start).count());
    phase_start = now;
  };

  const std::vector<char> finite = internal::check_finite_coordinates(mesh, defects);
  const internal::Element_status status = internal::check_element_indices(mesh, finite, defects);
  const internal::Cell_validity_table validity = internal::check_cell_validity(mesh, status, defects);
  phase_end("cells");
  const internal::Face_adjacency adjacency =
    internal::check_face_conformity(mesh, status, defects, report.warnings);
  phase_end("face conformity");
  internal::check_boundary_closure(mesh, status, defects, report.warnings);
  internal::check_patch_ids(mesh, status, defects);
  phase_end("boundary");
  internal::Overlap_checker<Hybrid_mesh_3<GT>> overlaps(mesh, status, validity, adjacency);
  if(options.check_overlaps) {
    overlaps.check_cells_against_boundary_faces(defects);
    internal::check_boundary_self_intersection(mesh, status, defects);
    phase_end("overlaps");
  }
  internal::check_duplicate_vertices(mesh, finite, defects);
  internal::check_unused_vertices(mesh, status, defects);
  phase_end("vertices");

  // The volumes are comparable only if every element could be read.
  if(report.count(Defect_kind::index_out_of_range) == 0 && report.count(Defect_kind::repeated_vertex_in_cell) == 0 &&
     report.count(Defect_kind::non_finite_coordinate) == 0)
    internal::check_enclosed_volume(mesh, status, adjacency, report, defects);
  else
    report.warnings.push_back("volume cross-check skipped: some elements cannot be read");
  phase_end("volume");

  // Vertex-disjoint cells cannot meet in a mesh that passes the checks above
  // (the degree argument): the test of their pairs only names the cells of a
  // mesh already found faulty, unless it is asked for.
  if(options.check_overlaps && (options.always_test_cell_pairs || defects.number_of_defects() > 0)) {
    overlaps.check_vertex_disjoint_cells(defects);
    phase_end("cell pairs");
  }

  if(mesh.number_of_cells() == 0)
    report.warnings.push_back("the mesh has no cells");
  if(options.compute_quality) {
    report.quality = internal::compute_mesh_quality(mesh, status, adjacency);
    phase_end("quality");
  }
  return report;
}

/// \ingroup PkgSemistructuredMesh3Check
///
/// Prints `report` for people: the verdict, the defects (counts by kind and
/// the listed messages), the warnings, and the quality figures as aligned
/// tables (cells by type and region, tetrahedron dihedral-angle histogram,
/// face figures, boundary layers).
inline void print_report(std::ostream& out, const Mesh_check_report& report)
{
  internal::print_check_report(out, report);
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_CHECK_MESH_H
