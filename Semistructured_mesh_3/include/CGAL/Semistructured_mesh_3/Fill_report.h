// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What `fill_with_tetrahedra()` did: counts, how hard closing the front was,
// the quality of the result, and the time spent in each phase.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_FILL_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_FILL_REPORT_H

#include <array>
#include <cstddef>
#include <iomanip>
#include <ostream>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// The summary returned by `fill_with_tetrahedra()`.
struct Fill_report
{
  /// \name Input
  /// @{
  std::size_t number_of_front_faces = 0;
  std::size_t number_of_front_vertices = 0;
  std::size_t number_of_shells = 0; ///< connected components of the front
  double region_volume = 0;         ///< volume enclosed by the front
  /// @}

  /// \name Output
  /// @{
  std::size_t number_of_tetrahedra = 0;
  std::size_t number_of_interior_vertices = 0; ///< vertices added inside the region
  double meshed_volume = 0;                    ///< sum of the volumes of the tetrahedra
  /// @}

  /// \name Closing the front
  /// @{
  std::size_t number_of_postponements = 0;      ///< times a face failed and was put back in the queue
  std::size_t number_of_retreats = 0;           ///< rounds of deleting tetrahedra around stuck faces
  std::size_t number_of_deleted_tetrahedra = 0; ///< tetrahedra deleted by those rounds
  std::size_t number_of_pocket_fills = 0;       ///< pockets closed from a star point
  /// @}

  /// \name Optimisation
  /// @{
  std::size_t number_of_flips_2_3 = 0;
  std::size_t number_of_flips_3_2 = 0;
  std::size_t number_of_flips_4_4 = 0;
  std::size_t number_of_edge_removals = 0;    ///< edges shared by 5 to 7 tetrahedra removed
  std::size_t number_of_vertex_insertions = 0; ///< vertices added where a small dihedral angle stayed
  std::size_t number_of_smoothing_moves = 0;
  /// @}

  /// \name Quality (dihedral angles in degrees, over all tetrahedra made)
  /// @{
  double minimum_dihedral_angle = 0;
  double maximum_dihedral_angle = 0;
  double mean_dihedral_angle = 0;
  /// `dihedral_angle_histogram[i]` counts the angles in `[10 i, 10 (i+1))` degrees.
  std::array<std::size_t, 18> dihedral_angle_histogram{};
  /// @}

  /// \name Time per phase, in seconds
  /// @{
  double seconds_input_checks = 0;
  double seconds_sizing = 0;
  double seconds_advancing_front = 0; ///< the front loop, first pass
  double seconds_closure = 0;         ///< retreats, re-advancing and pocket fills
  double seconds_optimization = 0;
  double seconds_total = 0;
  /// @}
};

/// \ingroup PkgSemistructuredMesh3Ref
/// Prints `r` for people (the command-line program's summary of the fill): counts,
/// closure effort, optimisation, dihedral angles with their histogram as an aligned
/// table (10 degree bins, count and share of all angles), and the time per phase.
inline void print_report(std::ostream& os, const Fill_report& r)
{
  os << "front: " << r.number_of_front_faces << " faces, " << r.number_of_front_vertices << " vertices, "
     << r.number_of_shells << " shell(s), volume " << r.region_volume << "\n"
     << "fill: " << r.number_of_tetrahedra << " tetrahedra, " << r.number_of_interior_vertices
     << " interior vertices, volume " << r.meshed_volume << "\n"
     << "closure: " << r.number_of_postponements << " postponements, " << r.number_of_retreats << " retreats ("
     << r.number_of_deleted_tetrahedra << " tetrahedra deleted), " << r.number_of_pocket_fills << " pocket fills\n"
     << "optimisation: " << r.number_of_flips_2_3 << " 2-3, " << r.number_of_flips_3_2 << " 3-2, "
     << r.number_of_flips_4_4 << " 4-4 flips, " << r.number_of_edge_removals << " edge removals, "
     << r.number_of_vertex_insertions << " vertex insertions, " << r.number_of_smoothing_moves << " smoothing moves\n"
     << "dihedral angles: min " << r.minimum_dihedral_angle << ", mean " << r.mean_dihedral_angle << ", max "
     << r.maximum_dihedral_angle << "\n";
  std::size_t total = 0;
  for(std::size_t c : r.dihedral_angle_histogram)
    total += c;
  const std::ios_base::fmtflags flags = os.flags();
  const std::streamsize precision = os.precision();
  os << "  degrees      angles   share\n";
  for(std::size_t i = 0; i < r.dihedral_angle_histogram.size(); ++i) {
    const std::size_t c = r.dihedral_angle_histogram[i];
    os << "  " << std::setw(3) << 10 * i << "-" << std::left << std::setw(3) << 10 * (i + 1) << std::right
       << std::setw(12) << c << std::setw(7) << std::fixed << std::setprecision(2)
       << (total > 0 ? 100.0 * double(c) / double(total) : 0.0) << "%\n";
    os.flags(flags);
    os.precision(precision);
  }
  os << "time (s): checks " << r.seconds_input_checks << ", sizing " << r.seconds_sizing << ", front "
     << r.seconds_advancing_front << ", closure " << r.seconds_closure << ", optimisation "
     << r.seconds_optimization << ", total " << r.seconds_total << "\n";
}

/// \ingroup PkgSemistructuredMesh3Ref
/// Writes `r` as `print_report()` does.
inline std::ostream& operator<<(std::ostream& os, const Fill_report& r)
{
  print_report(os, r);
  return os;
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_FILL_REPORT_H
