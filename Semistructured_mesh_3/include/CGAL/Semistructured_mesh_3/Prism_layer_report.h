// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Prism_layer_report: what remove_invalid_prisms() achieved, per viscous
// patch (prisms kept, removed and why, layer coverage, thickness reached,
// worst quality), and the data the next stages need (the node heights, the
// renumbering of the vertices, the wall faces left bare). print_report()
// shows it as tables.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_PRISM_LAYER_REPORT_H
#define CGAL_SEMISTRUCTURED_MESH_3_PRISM_LAYER_REPORT_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Quality_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Mesh_check/Report_printing.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Layers
/// Why a prism of the inflated stack is not in the final layers.
enum class Prism_removal_reason : int {
  invalid_volume = 0,  ///< a tetrahedron of an admissible split is not positive (exact)
  crossing_cell,       ///< it crosses an accepted cell of the layers (exact, front order)
  crossing_boundary,   ///< it crosses a boundary face of the domain (exact)
  quality,             ///< it breaks a quality bound (twist, skew, aspect ratio, split dihedral angle, or the
                       ///< skewness of one of its faces, OpenFOAM's measure)
  above_removed,       ///< a prism below it in its column was removed
  neighbour_rings,     ///< removed with the rings of neighbours grown around a removed prism
  stepped_front        ///< removed or collapsed (into a pyramid or tetrahedron) to make the stepped front
};

/// \ingroup PkgSemistructuredMesh3Layers
/// Number of values of `Prism_removal_reason`.
constexpr std::size_t number_of_prism_removal_reasons = 7;

/// \ingroup PkgSemistructuredMesh3Layers
inline const char* to_string(Prism_removal_reason reason)
{
  switch(reason) {
  case Prism_removal_reason::invalid_volume: return "invalid_volume";
  case Prism_removal_reason::crossing_cell: return "crossing_cell";
  case Prism_removal_reason::crossing_boundary: return "crossing_boundary";
  case Prism_removal_reason::quality: return "quality";
  case Prism_removal_reason::above_removed: return "above_removed";
  case Prism_removal_reason::neighbour_rings: return "neighbour_rings";
  case Prism_removal_reason::stepped_front: return "stepped_front";
  }
  return "unknown";
}

/// \ingroup PkgSemistructuredMesh3Layers
/// The layers of one viscous patch after `remove_invalid_prisms()`.
struct Patch_layer_report
{
  Patch_id patch = -1;
  std::string name;
  int number_of_layers = 0;         ///< the number of layers asked for on the patch
  std::size_t wall_faces = 0;       ///< viscous faces of the patch (prism columns)
  /// The prisms of the inflated stack: `wall_faces * number_of_layers`, and more where the patch meets a
  /// patch with more layers (the cells a column has above its lowest node are pyramids and tetrahedra).
  std::size_t prisms_inflated = 0;
  std::size_t prisms_kept = 0;      ///< prisms left unchanged
  std::size_t pyramids = 0;         ///< cells made by collapsing one vertical edge of a prism
  std::size_t tetrahedra = 0;       ///< cells made by collapsing two vertical edges of a prism
  /// Prisms not kept as prisms, by the reason (indexed by `Prism_removal_reason`);
  /// a prism collapsed into a pyramid or a tetrahedron counts under its reason too.
  std::array<std::size_t, number_of_prism_removal_reasons> prisms_removed{};
  std::size_t faces_with_all_layers = 0;  ///< wall faces whose column keeps all the cells it was inflated with
  std::size_t faces_with_some_layer = 0;  ///< wall faces with at least one cell above them
  /// Per wall face: the mean height of the column's top over its wall, divided
  /// by the same for the inflated stack (1 = the full thickness).
  Value_statistics thickness_fraction;
  /// Per wall face: the mean over its nodes of the height their column reaches
  /// divided by the thickness asked for (the automatic thickness field's
  /// thinning in concave corners and gaps and the removal both count).
  Value_statistics thickness_of_requested;
  /// The centroid of the wall face whose column is the thinnest for what was
  /// asked (the least `thickness_of_requested`).
  std::array<double, 3> thinnest_column{{0, 0, 0}};
  /// The worst place of the patch: the wall face whose column keeps the
  /// fewest of its prisms (the thinnest for what was asked among those), its
  /// centroid, the prisms it keeps and why it lost the first one it lost
  /// (`Column_coverage::reason`; -1 when it keeps them all).
  std::array<double, 3> worst_column{{0, 0, 0}};
  int worst_column_prisms = -1; ///< the prisms kept by that column (-1: the patch has no wall face)
  int worst_column_inflated = 0; ///< the prisms it was inflated with
  int worst_column_reason = -1;  ///< a `Prism_removal_reason`, or -1
  /// The least dihedral angle (degrees) of the tetrahedra of the admissible splits of the kept cells.
  double min_split_dihedral_angle = 180;
  double max_prism_twist_angle = 0; ///< degrees, over the kept prisms
  double max_prism_skew_angle = 0;  ///< degrees, over the kept prisms

  std::size_t removed(Prism_removal_reason reason) const { return prisms_removed[std::size_t(reason)]; }
  std::size_t total_removed() const
  {
    std::size_t n = 0;
    for(std::size_t c : prisms_removed)
      n += c;
    return n;
  }
  /// Percentage of the wall faces with all layers.
  double full_coverage() const { return wall_faces == 0 ? 100.0 : 100.0 * double(faces_with_all_layers) / double(wall_faces); }
  /// Percentage of the wall faces with at least one layer.
  double partial_coverage() const
  {
    return wall_faces == 0 ? 100.0 : 100.0 * double(faces_with_some_layer) / double(wall_faces);
  }
};

/// \ingroup PkgSemistructuredMesh3Layers
///
/// What `remove_invalid_prisms()` found and did.
///
/// Besides the figures, it carries what the stages after it need, since the
/// vertices of `Layer_stack::mesh` are renumbered (the vertices no cell uses
/// any more are dropped, so that `check_mesh()` accepts the mesh):
/// `new_vertex_index` maps the stack's numbering `k * number_of_nodes() + i`
/// (`Layer_stack::vertex(i, k)` before the call) to the new one, or -1; and
/// `removed_columns` are the columns left with no cell: their wall faces
/// (`Layer_stack::surface_face_of_column`) are part of the interior front and
/// of the final boundary, but not of `stack.mesh` (a face on no cell would be
/// an orphan face there, and its vertices may be used by no cell).
/// \ingroup PkgSemistructuredMesh3Layers
/// The name of a `Column_coverage::reason`: "none" for -1, else `to_string()` of the reason.
inline const char* column_loss_name(int reason)
{
  if(reason < 0 || std::size_t(reason) >= number_of_prism_removal_reasons)
    return "none";
  return to_string(Prism_removal_reason(reason));
}

/// \ingroup PkgSemistructuredMesh3Layers
/// What one wall face (one column) kept.
struct Column_coverage
{
  int prisms_inflated = 0; ///< the prisms the column was inflated with
  int prisms_kept = 0;     ///< of those, the prisms left whole (the column's lowest layers)
  /// Why the column lost the lowest prism it lost, as a `Prism_removal_reason`
  /// (a collapsed cell above its prisms counts as `stepped_front`); -1 when
  /// it keeps every cell it was inflated with.
  int reason = -1;
};

struct Prism_layer_report
{
  int number_of_layers = 0;
  /// One entry per viscous patch, in patch id order.
  std::vector<Patch_layer_report> patches;
  /// One entry per patch that is not inflated but carries an apron past a flat
  /// junction (see `inflate_layers()`, option `flat_junction_angle`), in patch
  /// id order; not in `total()`: its faces are no wall faces.
  std::vector<Patch_layer_report> aprons;
  /// Rounds of check, tag and removal until every cell passed.
  int number_of_rounds = 0;
  /// Of those, the rounds where no two cells crossed and a certificate said so without testing pairs of
  /// cells: every cell valid, and none meeting a boundary face of the layer region (the column tops, the
  /// exposed sides) in more than what they share (the degree argument of `check_mesh()`). Elsewhere the
  /// cells were tested against the cells around them, layer by layer from the wall.
  int number_of_certified_rounds = 0;
  /// Cell pairs and cell-face pairs whose boxes overlapped and were decided exactly (all rounds).
  std::size_t number_of_exact_tests = 0;
  /// Seconds spent in the checks (all rounds).
  double check_seconds = 0;
  /// The largest aspect ratio of a triangle of the front the layers expose
  /// (longest edge over the height onto it, times sqrt(3)/2: 1 for an
  /// equilateral triangle).
  double max_front_aspect_ratio = 0;
  /// The largest skewness (OpenFOAM's measure) of a face of the kept cells
  /// shared by two of them or lying on a patch the layers slide on.
  double max_face_skewness = 0;
  /// Per node: the layer its column of vertices reaches (0 = the wall).
  std::vector<int> node_height;
  /// Per node: the fraction of its inflated thickness it keeps (below 1 where
  /// the checks thinned it to level a tilted column top, every layer kept).
  std::vector<double> node_thinning;
  /// Nodes the checks thinned (`node_thinning` below 1), and the least fraction among them.
  std::size_t number_of_thinned_nodes = 0;
  double min_node_thinning = 1;
  /// Per vertex of the inflated stack: its index in the final `stack.mesh`, or -1 if it was dropped.
  std::vector<std::int64_t> new_vertex_index;
  /// The columns (indices into `Layer_stack::surface_face_of_column`) left with no cell.
  std::vector<std::size_t> removed_columns;
  /// Per column (indices into `Layer_stack::surface_face_of_column`): what its wall face kept.
  std::vector<Column_coverage> columns;

  /// The sums over the patches (`patch == -1`, `name == "all"`).
  Patch_layer_report total() const
  {
    Patch_layer_report t;
    t.name = "all";
    for(const Patch_layer_report& p : patches) {
      t.number_of_layers = (std::max)(t.number_of_layers, p.number_of_layers);
      t.wall_faces += p.wall_faces;
      t.prisms_inflated += p.prisms_inflated;
      t.prisms_kept += p.prisms_kept;
      t.pyramids += p.pyramids;
      t.tetrahedra += p.tetrahedra;
      for(std::size_t r = 0; r < number_of_prism_removal_reasons; ++r)
        t.prisms_removed[r] += p.prisms_removed[r];
      t.faces_with_all_layers += p.faces_with_all_layers;
      t.faces_with_some_layer += p.faces_with_some_layer;
      t.thickness_fraction.merge(p.thickness_fraction);
      if(p.thickness_of_requested.count > 0 &&
         (t.thickness_of_requested.count == 0 || p.thickness_of_requested.min < t.thickness_of_requested.min))
        t.thinnest_column = p.thinnest_column;
      if(p.worst_column_prisms >= 0 &&
         (t.worst_column_prisms < 0 || p.worst_column_prisms < t.worst_column_prisms)) {
        t.worst_column = p.worst_column;
        t.worst_column_prisms = p.worst_column_prisms;
        t.worst_column_inflated = p.worst_column_inflated;
        t.worst_column_reason = p.worst_column_reason;
      }
      t.thickness_of_requested.merge(p.thickness_of_requested);
      t.min_split_dihedral_angle = (std::min)(t.min_split_dihedral_angle, p.min_split_dihedral_angle);
      t.max_prism_twist_angle = (std::max)(t.max_prism_twist_angle, p.max_prism_twist_angle);
      t.max_prism_skew_angle = (std::max)(t.max_prism_skew_angle, p.max_prism_skew_angle);
    }
    return t;
  }
};

/// \ingroup PkgSemistructuredMesh3Layers
///
/// Prints `report` for people: per viscous patch and in total, the cells kept,
/// the prisms removed by reason, the coverage, the thickness reached and the
/// worst quality, as aligned tables.
inline void print_report(std::ostream& out, const Prism_layer_report& report)
{
  using internal::format_count;
  using internal::format_number;
  auto percent = [](double value) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << value << " %";
    return s.str();
  };
  std::vector<Patch_layer_report> rows = report.patches;
  rows.push_back(report.total());
  out << "Prism layers: " << report.number_of_layers << " layers, " << report.number_of_rounds
      << " rounds of checks (" << report.number_of_certified_rounds << " without a crossing, certified by the region's "
      << "boundary; " << report.number_of_exact_tests << " exact tests, " << format_number(report.check_seconds)
      << " s)\n";
  // thickness: the fraction of the thickness asked for that the columns reach
  internal::Text_table cells({"patch", "layers", "wall faces", "prisms", "kept", "pyramids", "tetrahedra",
                              "all layers", "some layer", "thickness min", "thickness mean"});
  for(const Patch_layer_report& p : rows)
    cells.add({p.name, p.number_of_layers > 0 ? std::to_string(p.number_of_layers) : std::string("-"),
               format_count(p.wall_faces), format_count(p.prisms_inflated), format_count(p.prisms_kept),
               format_count(p.pyramids), format_count(p.tetrahedra), percent(p.full_coverage()),
               percent(p.partial_coverage()), internal::format_min(p.thickness_of_requested),
               internal::format_mean(p.thickness_of_requested)});
  cells.print(out);
  if(!report.aprons.empty()) {
    out << "Aprons past flat junctions (the layers taper off on a patch that is not inflated)\n";
    internal::Text_table aprons({"patch", "faces", "prisms", "kept", "pyramids", "tetrahedra", "all layers",
                                 "some layer", "min split dihedral (deg)"});
    for(const Patch_layer_report& p : report.aprons)
      aprons.add({p.name, format_count(p.wall_faces), format_count(p.prisms_inflated), format_count(p.prisms_kept),
                  format_count(p.pyramids), format_count(p.tetrahedra), percent(p.full_coverage()),
                  percent(p.partial_coverage()), format_number(p.min_split_dihedral_angle)});
    aprons.print(out);
  }
  out << "Thinnest column (of the thickness asked for)\n";
  internal::Text_table thinnest({"patch", "fraction", "at"});
  for(const Patch_layer_report& p : report.patches) {
    std::ostringstream at;
    at << "(" << format_number(p.thinnest_column[0]) << ", " << format_number(p.thinnest_column[1]) << ", "
       << format_number(p.thinnest_column[2]) << ")";
    thinnest.add({p.name, internal::format_min(p.thickness_of_requested), at.str()});
  }
  thinnest.print(out);
  out << "Worst place (the wall face keeping the fewest of its prisms)\n";
  internal::Text_table worst({"patch", "prisms kept", "at", "first loss"});
  for(const Patch_layer_report& p : report.patches) {
    if(p.worst_column_prisms < 0)
      continue;
    std::ostringstream at;
    at << "(" << format_number(p.worst_column[0]) << ", " << format_number(p.worst_column[1]) << ", "
       << format_number(p.worst_column[2]) << ")";
    worst.add({p.name, std::to_string(p.worst_column_prisms) + " of " + std::to_string(p.worst_column_inflated),
               at.str(), column_loss_name(p.worst_column_reason)});
  }
  worst.print(out);
  out << "Prisms removed, by reason\n";
  std::vector<std::string> header{"patch"};
  for(std::size_t r = 0; r < number_of_prism_removal_reasons; ++r)
    header.push_back(to_string(Prism_removal_reason(r)));
  internal::Text_table removed(header);
  for(const Patch_layer_report& p : rows) {
    std::vector<std::string> row{p.name};
    for(std::size_t r = 0; r < number_of_prism_removal_reasons; ++r)
      row.push_back(format_count(p.prisms_removed[r]));
    removed.add(row);
  }
  removed.print(out);
  out << "Worst quality of the cells kept\n";
  internal::Text_table quality({"patch", "min split dihedral (deg)", "max twist (deg)", "max skew (deg)"});
  for(const Patch_layer_report& p : rows)
    quality.add({p.name, format_number(p.min_split_dihedral_angle), format_number(p.max_prism_twist_angle),
                 format_number(p.max_prism_skew_angle)});
  quality.print(out);
  if(report.number_of_thinned_nodes > 0)
    out << "Thinned to level the front (every layer kept): " << report.number_of_thinned_nodes
        << " nodes, down to " << format_number(report.min_node_thinning) << " of their thickness\n";
  out << "Faces of the layers: worst skewness " << format_number(report.max_face_skewness)
      << " (OpenFOAM's measure, of the cells kept)\n";
  out << "Front: worst triangle aspect ratio " << format_number(report.max_front_aspect_ratio) << ", "
      << report.removed_columns.size() << " wall faces left bare\n";
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_PRISM_LAYER_REPORT_H
