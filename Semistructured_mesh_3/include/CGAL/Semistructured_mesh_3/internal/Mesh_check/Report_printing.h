// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The check report as aligned text tables, for people.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_REPORT_PRINTING_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_REPORT_PRINTING_H

#include <CGAL/Semistructured_mesh_3/Mesh_check_report.h>

#include <algorithm>
#include <cstddef>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// A table of strings printed with each column as wide as its widest cell;
/// the first column is left-aligned, the others right-aligned.
class Text_table
{
public:
  explicit Text_table(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }

  void print(std::ostream& out, const std::string& indent = "  ") const
  {
    std::vector<std::size_t> width;
    for(const auto& row : rows_)
      for(std::size_t c = 0; c < row.size(); ++c) {
        if(width.size() <= c)
          width.push_back(0);
        width[c] = (std::max)(width[c], row[c].size());
      }
    for(const auto& row : rows_) {
      out << indent;
      for(std::size_t c = 0; c < row.size(); ++c) {
        if(c > 0)
          out << "  ";
        out << (c == 0 ? std::left : std::right) << std::setw(int(width[c])) << row[c];
      }
      out << std::right << '\n';
    }
  }

private:
  std::vector<std::vector<std::string>> rows_;
};

inline std::string format_number(double value)
{
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

inline std::string format_count(std::size_t value) { return std::to_string(value); }

inline std::string format_min(const Value_statistics& s) { return s.empty() ? "-" : format_number(s.min); }
inline std::string format_max(const Value_statistics& s) { return s.empty() ? "-" : format_number(s.max); }
inline std::string format_mean(const Value_statistics& s) { return s.empty() ? "-" : format_number(s.mean()); }

inline void print_quality(std::ostream& out, const Quality_report& q)
{
  out << "Cells\n";
  Text_table cells({"type", "count", "boundary_layer", "transition", "interior", "min volume", "max volume",
                    "min dihedral", "max dihedral", "max aspect ratio"});
  std::size_t total = 0;
  for(Cell_type type : {Cell_type::tetrahedron, Cell_type::pyramid, Cell_type::prism}) {
    const Cell_type_quality& c = q.of(type);
    total += c.count;
    cells.add({to_string(type), format_count(c.count), format_count(c.count_by_region[0]),
               format_count(c.count_by_region[1]), format_count(c.count_by_region[2]), format_min(c.volume),
               format_max(c.volume), format_min(c.dihedral_angle), format_max(c.dihedral_angle),
               format_max(c.aspect_ratio)});
  }
  cells.add({"all", format_count(total), "", "", "", "", "", "", "", ""});
  cells.print(out);

  if(q.of(Cell_type::tetrahedron).count > 0) {
    out << "Tetrahedron dihedral angles (degrees)\n";
    Text_table histogram({"range", "count", "share"});
    const double all = double(6 * q.of(Cell_type::tetrahedron).count);
    for(std::size_t b = 0; b < Quality_report::number_of_dihedral_bins; ++b) {
      std::ostringstream range, share;
      range << Quality_report::dihedral_bin_bounds[b] << "-" << Quality_report::dihedral_bin_bounds[b + 1];
      share << std::fixed << std::setprecision(2) << 100.0 * double(q.tetrahedron_dihedral_histogram[b]) / all << " %";
      histogram.add({range.str(), format_count(q.tetrahedron_dihedral_histogram[b]), share.str()});
    }
    histogram.print(out);
  }

  out << "Faces (OpenFOAM checkMesh definitions)\n";
  Text_table faces({"measure", "value"});
  faces.add({"interior faces", format_count(q.number_of_interior_faces)});
  faces.add({"boundary faces", format_count(q.number_of_boundary_faces)});
  faces.add({"max non-orthogonality (deg)", format_number(q.max_non_orthogonality)});
  faces.add({"average non-orthogonality (deg)", format_number(q.average_non_orthogonality)});
  faces.add({"faces over 70 deg", format_count(q.number_of_severely_non_orthogonal_faces)});
  faces.add({"max skewness", format_number(q.max_skewness)});
  faces.add({"max interior skewness", format_number(q.max_interior_skewness)});
  faces.add({"max boundary skewness", format_number(q.max_boundary_skewness)});
  faces.add({"faces skewed over 4", format_count(q.number_of_highly_skewed_faces)});
  faces.add({"min face flatness", format_number(q.min_face_flatness)});
  faces.add({"max neighbour volume ratio", format_number(q.max_neighbour_volume_ratio)});
  faces.print(out);

  if(!q.layers.empty()) {
    out << "Boundary layers\n";
    Text_table layers({"layer", "cells", "min height", "mean height", "max height", "min volume",
                       "max aspect ratio"});
    for(const Layer_quality& l : q.layers)
      layers.add({std::to_string(l.layer), format_count(l.number_of_cells), format_min(l.height),
                  format_mean(l.height), format_max(l.height), format_min(l.volume), format_max(l.aspect_ratio)});
    layers.print(out);
  }
}

inline void print_check_report(std::ostream& out, const Mesh_check_report& report)
{
  out << "Mesh check: " << (report.valid() ? "VALID" : "INVALID") << " (" << report.number_of_defects()
      << " defects, " << report.warnings.size() << " warnings)\n";
  if(!report.valid()) {
    out << "Defects\n";
    Text_table counts({"kind", "count"});
    for(std::size_t k = 0; k < number_of_defect_kinds; ++k)
      if(report.defect_counts[k] > 0)
        counts.add({to_string(Defect_kind(k)), format_count(report.defect_counts[k])});
    counts.print(out);
    for(const Defect& d : report.defects)
      out << "  " << to_string(d.kind) << ": " << d.message << '\n';
    const std::size_t listed = report.defects.size();
    if(listed < report.number_of_defects())
      out << "  (" << report.number_of_defects() - listed << " more not listed)\n";
  }
  if(!report.warnings.empty()) {
    out << "Warnings\n";
    for(const std::string& w : report.warnings)
      out << "  " << w << '\n';
  }
  out << "Volume: cells " << format_number(report.cell_volume) << ", enclosed by the boundary "
      << format_number(report.boundary_volume) << '\n';
  if(report.quality.computed)
    print_quality(out, report.quality);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_MESH_CHECK_REPORT_PRINTING_H
