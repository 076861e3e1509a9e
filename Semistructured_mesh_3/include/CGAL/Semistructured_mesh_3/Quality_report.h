// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality_report: the quality figures `check_mesh()` computes, per cell type,
// per face and per boundary layer. Plain data, so code can read it and
// `print_report()` can show it as tables.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_QUALITY_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_QUALITY_REPORT_H

#include <CGAL/Hybrid_mesh_3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Check
/// Count, minimum, maximum and mean of a set of values. An empty set has
/// `count == 0`, `min == +infinity` and `max == -infinity`.
struct Value_statistics
{
  std::size_t count = 0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0;

  void add(double value)
  {
    ++count;
    min = (std::min)(min, value);
    max = (std::max)(max, value);
    sum += value;
  }

  void merge(const Value_statistics& other)
  {
    count += other.count;
    min = (std::min)(min, other.min);
    max = (std::max)(max, other.max);
    sum += other.sum;
  }

  bool empty() const { return count == 0; }
  /// The mean, or 0 for an empty set.
  double mean() const { return count == 0 ? 0.0 : sum / double(count); }
};

/// \ingroup PkgSemistructuredMesh3Check
/// Quality figures of the cells of one type.
struct Cell_type_quality
{
  /// Number of cells of this type that the quality pass measured.
  std::size_t count = 0;
  /// Number of cells of this type in each region, indexed by `Cell_region`.
  std::array<std::size_t, 3> count_by_region{{0, 0, 0}};
  /// Cell volume, computed as OpenFOAM does (a pyramid on each face from the
  /// mean of the face centres; a quadrilateral face is a triangle fan around
  /// its mean point), so the numbers match `checkMesh`.
  Value_statistics volume;
  /// Aspect ratio, 1 for the ideal cell:
  /// - tetrahedron: longest edge / (2 sqrt(6) inradius);
  /// - pyramid and prism: longest edge / shortest edge.
  Value_statistics aspect_ratio;
  /// Dihedral angles, in degrees, between every two faces of the cell that
  /// share an edge (a quadrilateral face is taken with its area vector).
  Value_statistics dihedral_angle;
};

/// \ingroup PkgSemistructuredMesh3Check
/// Quality figures of one layer of boundary-layer cells.
struct Layer_quality
{
  int layer = 0;                ///< the layer index, 1 at the wall
  std::size_t number_of_cells = 0; ///< all cells of the layer, of any type
  /// Height of the layer's prisms: the mean length of the three edges that
  /// join the bottom to the top triangle.
  Value_statistics height;
  Value_statistics volume;       ///< as in `Cell_type_quality::volume`
  Value_statistics aspect_ratio; ///< as in `Cell_type_quality::aspect_ratio`
};

/// \ingroup PkgSemistructuredMesh3Check
/// The quality report of `check_mesh()`. Only cells whose vertices exist and
/// have finite coordinates are measured; the face figures use the faces the
/// conformity check matched.
///
/// The face figures follow OpenFOAM's `checkMesh` (`primitiveMeshCheck`):
/// - non-orthogonality of an interior face: the angle between the line joining
///   the two cell centres and the face area vector;
/// - skewness of an interior face: the distance from the face centre to the
///   point where the owner-neighbour line crosses the face plane, divided by
///   the larger of 0.2 |owner-neighbour distance| and the extent of the face
///   in the direction of that offset; a boundary face uses the mirror image
///   of its cell centre (0.4 instead of 0.2);
/// - flatness of a quadrilateral: the magnitude of its area vector divided by
///   the sum of the areas of its fan triangles (1 for a plane face).
struct Quality_report
{
  /// Number of bins of the tetrahedron dihedral-angle histogram.
  static constexpr std::size_t number_of_dihedral_bins = 20;
  /// Bin `i` of the histogram holds the angles in
  /// `[dihedral_bin_bounds[i], dihedral_bin_bounds[i+1])` degrees (the last bin
  /// includes 180): fine bins near the degenerate ends 0 and 180.
  static constexpr std::array<double, number_of_dihedral_bins + 1> dihedral_bin_bounds{
    {0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 175, 180}};

  /// False if `Check_options::compute_quality` was off.
  bool computed = false;
  /// Figures per cell type, indexed by `Cell_type`.
  std::array<Cell_type_quality, 3> cell_types;
  /// Histogram of the dihedral angles of the tetrahedra (6 per tetrahedron).
  std::array<std::size_t, number_of_dihedral_bins> tetrahedron_dihedral_histogram{};

  std::size_t number_of_interior_faces = 0; ///< faces shared by two measured cells
  std::size_t number_of_boundary_faces = 0; ///< boundary faces on a measured cell
  /// Non-orthogonality over the interior faces, in degrees: the maximum, and
  /// `checkMesh`'s average (the angle whose cosine is the mean cosine).
  double max_non_orthogonality = 0;
  double average_non_orthogonality = 0;
  /// Interior faces more non-orthogonal than 70 degrees (`checkMesh`'s threshold).
  std::size_t number_of_severely_non_orthogonal_faces = 0;
  /// Skewness: over all faces (`checkMesh`'s "Max skewness"), interior faces, boundary faces.
  double max_skewness = 0;
  double max_interior_skewness = 0;
  double max_boundary_skewness = 0;
  /// Faces more skewed than 4 (`checkMesh`'s threshold).
  std::size_t number_of_highly_skewed_faces = 0;
  /// The least flatness of a quadrilateral face (1 if there is none).
  double min_face_flatness = 1;
  /// The largest ratio of the volumes of two cells sharing a face (1 if none);
  /// large values show a jump of cell size, e.g. at the edge of the layers.
  double max_neighbour_volume_ratio = 1;
  /// The boundary-layer cells, one entry per layer index, sorted by layer.
  std::vector<Layer_quality> layers;

  const Cell_type_quality& of(Cell_type type) const { return cell_types[std::size_t(type)]; }
  Cell_type_quality& of(Cell_type type) { return cell_types[std::size_t(type)]; }
};

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_QUALITY_REPORT_H
