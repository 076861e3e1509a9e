// Option parsing shared by the ssmesh commands: numbers, per-patch sizes, and
// the built-in sizing of a gallery case.
#ifndef SSMESH_OPTIONS_H
#define SSMESH_OPTIONS_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Exact_geometry_report.h>
#include <CGAL/Semistructured_mesh_3/IO/CAD_tessellation.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ssmesh {

/// The finite number `text` is, for `option` (named in the error otherwise).
inline double number(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(value))
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " needs a number, not '" + text + "'");
  return value;
}

/// The positive finite number `text` is, for `option`.
inline double positive_number(const std::string& option, const std::string& text)
{
  const double value = number(option, text);
  if(!(value > 0))
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " needs a positive number, not '" + text +
                                                   "'");
  return value;
}

/// The patch name and size of `NAME=SIZE`, the value of `--patch-size`.
inline std::pair<std::string, double> parse_patch_size(const std::string& spec)
{
  const std::size_t eq = spec.find('=');
  if(eq == std::string::npos || eq == 0)
    throw CGAL::Semistructured_mesh_3::Input_error("option --patch-size needs NAME=SIZE, not '" + spec + "'");
  return {spec.substr(0, eq), positive_number("--patch-size " + spec.substr(0, eq), spec.substr(eq + 1))};
}

/// The gallery case an input names (`gallery:NAME` or `gallery:NAME?p=v...`),
/// with the patch names of that specification (merged by kind with
/// `merged=1`), or none for a file.
inline std::optional<CGAL::Semistructured_mesh_3::Gallery_case> gallery_case_of(const std::string& input)
{
  if(input.rfind("gallery:", 0) != 0)
    return std::nullopt;
  return CGAL::Semistructured_mesh_3::gallery_case_of_spec(input);
}

/// The sizes to mesh with: the user's, else the gallery case's own (a patch
/// size of the user's replaces the case's for that patch only).
inline void apply_gallery_sizing(const std::optional<CGAL::Semistructured_mesh_3::Gallery_case>& gallery,
                                 double& size, std::map<std::string, double>& patch_sizes)
{
  if(!gallery)
    return;
  if(size == 0)
    size = gallery->edge_length;
  for(const auto& [name, length] : gallery->patch_edge_lengths)
    patch_sizes.emplace(name, length); // keeps the user's
}

/// The names of a comma-separated list, for `option` (no empty name).
inline std::vector<std::string> name_list(const std::string& option, const std::string& list)
{
  std::vector<std::string> names;
  std::size_t start = 0;
  while(true) {
    const std::size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if(name.empty())
      throw CGAL::Semistructured_mesh_3::Input_error("option " + option +
                                                     " needs patch names separated by commas, not '" + list + "'");
    names.push_back(name);
    if(comma == std::string::npos)
      return names;
    start = comma + 1;
  }
}

/// The numbers of `X,Y,Z,...` (exactly `count` of them), for `option`.
inline std::vector<double> number_list(const std::string& option, const std::string& list, std::size_t count,
                                       const std::string& form)
{
  std::vector<double> values;
  std::size_t start = 0;
  while(true) {
    const std::size_t comma = list.find(',', start);
    values.push_back(
        number(option, list.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if(comma == std::string::npos)
      break;
    start = comma + 1;
  }
  if(values.size() != count)
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " needs " + form + ", not '" + list + "' (" +
                                                   std::to_string(values.size()) + " numbers instead of " +
                                                   std::to_string(count) + ")");
  return values;
}

/// A refinement region of `--refine` (also the strings of a config's
/// "refinements" and of a gallery case):
///   box:X0,Y0,Z0,X1,Y1,Z1:SIZE      sphere:X,Y,Z,R:SIZE
///   cylinder:X0,Y0,Z0,X1,Y1,Z1,R:SIZE      wake:PATCH:DX,DY,DZ,LENGTH:SIZE[:RATE]
inline CGAL::Semistructured_mesh_3::Refinement_region parse_refinement(const std::string& option,
                                                                       const std::string& spec)
{
  using Region = CGAL::Semistructured_mesh_3::Refinement_region;
  const std::string forms = "box:X0,Y0,Z0,X1,Y1,Z1:SIZE, sphere:X,Y,Z,R:SIZE, cylinder:X0,Y0,Z0,X1,Y1,Z1,R:SIZE or "
                            "wake:PATCH:DX,DY,DZ,LENGTH:SIZE[:RATE]";
  std::vector<std::string> parts;
  std::size_t start = 0;
  while(true) {
    const std::size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if(colon == std::string::npos)
      break;
    start = colon + 1;
  }
  const auto refuse = [&] {
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " needs " + forms + ", not '" + spec + "'");
  };
  Region r;
  const std::string& kind = parts[0];
  const std::string what = option + " " + kind;
  if(kind == "box" || kind == "sphere" || kind == "cylinder") {
    if(parts.size() != 3)
      refuse();
    const std::size_t count = kind == "box" ? 6 : kind == "sphere" ? 4 : 7;
    const std::vector<double> v = number_list(what, parts[1], count,
                                              kind == "box"      ? "X0,Y0,Z0,X1,Y1,Z1"
                                              : kind == "sphere" ? "X,Y,Z,R"
                                                                 : "X0,Y0,Z0,X1,Y1,Z1,R");
    r.kind = kind == "box" ? Region::box : kind == "sphere" ? Region::sphere : Region::cylinder;
    r.from = {{v[0], v[1], v[2]}};
    if(kind == "sphere")
      r.radius = v[3];
    else
      r.to = {{v[3], v[4], v[5]}};
    if(kind == "cylinder")
      r.radius = v[6];
    r.size = positive_number(what + " SIZE", parts[2]);
  } else if(kind == "wake") {
    if(parts.size() != 4 && parts.size() != 5)
      refuse();
    if(parts[1].empty())
      refuse();
    r.kind = Region::wake;
    r.patch = parts[1];
    const std::vector<double> v = number_list(what, parts[2], 4, "DX,DY,DZ,LENGTH");
    r.direction = {{v[0], v[1], v[2]}};
    r.length = v[3];
    r.size = positive_number(what + " SIZE", parts[3]);
    if(parts.size() == 5)
      r.rate = number(what + " RATE", parts[4]);
  } else
    refuse();
  // the ranges, checked as the library does, with the option named
  CGAL::Semistructured_mesh_3::Sizing_field<CGAL::Exact_predicates_inexact_constructions_kernel> probe;
  probe.regions.push_back(r);
  try {
    probe.check();
  } catch(const CGAL::Semistructured_mesh_3::Input_error& e) {
    throw CGAL::Semistructured_mesh_3::Input_error("option " + option + " '" + spec + "': " + e.what());
  }
  return r;
}

/// The sizing options shared by `ssmesh surface` and `ssmesh mesh`.
struct Sizing_options
{
  double grading = 0;                    ///< 0: none
  std::vector<std::string> grading_from; ///< empty: the viscous patches
  std::vector<CGAL::Semistructured_mesh_3::Refinement_region> refinements;
  double gap_cells = -1; ///< negative: the default
  double max_cells = 5e7;
  bool grading_given = false, refinements_given = false;

  /// Takes `args[i]` (and its value) if it is a sizing option.
  template <class Value_of> bool parse(const std::string& a, std::size_t& i, const Value_of& value_of)
  {
    if(a == "--grading") {
      grading = number(a, value_of(i));
      if(!(grading > 1 && grading <= 3))
        throw CGAL::Semistructured_mesh_3::Input_error("option --grading needs a ratio in (1, 3], not " +
                                                       std::to_string(grading));
      grading_given = true;
    } else if(a == "--grading-from")
      grading_from = name_list(a, value_of(i));
    else if(a == "--refine") {
      refinements.push_back(parse_refinement(a, value_of(i)));
      refinements_given = true;
    } else if(a == "--gap-cells") {
      gap_cells = number(a, value_of(i));
      if(!(gap_cells == 0 || (gap_cells >= 0.5 && gap_cells <= 100)))
        throw CGAL::Semistructured_mesh_3::Input_error(
            "option --gap-cells needs 0 (off) or a number in [0.5, 100], not " + std::to_string(gap_cells));
    } else if(a == "--max-cells")
      max_cells = positive_number(a, value_of(i));
    else
      return false;
    return true;
  }

  /// Completes the options with a gallery case's own, where not given.
  void apply_gallery(const std::optional<CGAL::Semistructured_mesh_3::Gallery_case>& gallery)
  {
    if(!gallery)
      return;
    if(!grading_given && gallery->grading_ratio > 0) {
      grading = gallery->grading_ratio;
      if(grading_from.empty())
        grading_from = gallery->grading_from;
    }
    if(!refinements_given)
      for(const std::string& spec : gallery->refinements)
        refinements.push_back(parse_refinement("(gallery case " + gallery->name + ")", spec));
    if(gap_cells < 0 && gallery->gap_cells >= 0)
      gap_cells = gallery->gap_cells;
  }

  /// The field of these options with the global and patch sizes given.
  template <class K>
  CGAL::Semistructured_mesh_3::Sizing_field<K> field(double size, const std::map<std::string, double>& patch_sizes,
                                                     double curvature_tolerance = 0) const
  {
    CGAL::Semistructured_mesh_3::Sizing_field<K> f;
    f.global_size = size;
    f.patch_sizes = patch_sizes;
    f.curvature_tolerance = curvature_tolerance;
    if(grading > 0)
      f.gradings.push_back({grading_from, grading, 0});
    f.regions = refinements;
    if(gap_cells >= 0)
      f.gap_cells = gap_cells;
    return f;
  }
};

/// One line on what the sizing field does beyond the global and patch sizes
/// (nothing if it does nothing more): its parts and what the gap part refined.
template <class K> void print_sizing_line(std::ostream& out, const CGAL::Semistructured_mesh_3::Sizing_field<K>& field)
{
  std::string parts;
  for(const auto& g : field.gradings) {
    std::string from;
    for(const std::string& p : g.patches)
      from += (from.empty() ? "" : ",") + p;
    parts += (parts.empty() ? "" : "; ") + std::string("grading ") + std::to_string(g.ratio).substr(0, 5) + " from " +
             (from.empty() ? std::string("the viscous patches") : from);
  }
  for(const auto& r : field.regions)
    parts += (parts.empty() ? "" : "; ") + CGAL::Semistructured_mesh_3::Sizing_field<K>::kind_name(r.kind) +
             " region at " + std::to_string(r.size).substr(0, 7);
  if(field.is_bound() && field.number_of_gap_refinements() > 0)
    parts += (parts.empty() ? "" : "; ") + std::string("gaps: ") + std::to_string(field.number_of_gap_refinements()) +
             " surface samples refined, down to " + std::to_string(field.smallest_gap_size()).substr(0, 8);
  if(!parts.empty())
    out << "sizing: global " << field.bound_global_size() << "; " << parts << "\n";
}

/// Takes `args[i]` if it is an option of CAD input (consuming its value):
/// --patch NAME=ID,ID,... (faces grouped into a patch; repeatable),
/// --chord-tolerance F, --angular-tolerance DEGREES, --unit mm|cm|m|in|ft.
template <class Value_of>
bool parse_cad_option(const std::string& a, std::size_t& i, Value_of&& value_of,
                      CGAL::Semistructured_mesh_3::IO::CAD_options& cad)
{
  using CGAL::Semistructured_mesh_3::Input_error;
  if(a == "--patch") {
    const std::string spec = value_of(i);
    const std::size_t eq = spec.find('=');
    if(eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw Input_error("option --patch needs NAME=ID,ID,... (CAD face ids), not '" + spec + "'");
    std::vector<int>& ids = cad.patches[spec.substr(0, eq)];
    for(const std::string& id : name_list("--patch " + spec.substr(0, eq), spec.substr(eq + 1))) {
      const double value = number("--patch " + spec.substr(0, eq), id);
      if(!(value >= 1 && value <= 1e9 && value == std::floor(value)))
        throw Input_error("option --patch " + spec.substr(0, eq) + " needs face ids (whole numbers from 1), not '" +
                          id + "'");
      ids.push_back(int(value));
    }
  } else if(a == "--chord-tolerance")
    cad.chord_tolerance = positive_number(a, value_of(i));
  else if(a == "--angular-tolerance")
    cad.angular_tolerance = positive_number(a, value_of(i));
  else if(a == "--unit")
    cad.length_unit = value_of(i);
  else
    return false;
  return true;
}

/// The input surface: `gallery:SPEC`, a tagged surface file, or a CAD file
/// (whose summary is printed); see input_surface.cpp.
CGAL::Semistructured_mesh_3::Tagged_surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel>
read_input_surface(const std::string& input, const CGAL::Semistructured_mesh_3::IO::CAD_options& cad,
                   const CGAL::Semistructured_mesh_3::Tagged_surface_requirements& requirements = {});

/// The formats an input can be, for messages.
inline const char* input_formats()
{
  return "a surface file (.stl .obj .ply .off .msh), a CAD file (.step .stp .iges .igs .brep) or gallery:NAME";
}

/// One line on the nodes moved onto the CAD surfaces (nothing for other input).
inline void print_exact_geometry(std::ostream& out, const CGAL::Semistructured_mesh_3::Exact_geometry_report& r,
                                 const std::string& indent = "")
{
  if(!r.applied)
    return;
  char line[400];
  std::snprintf(line, sizeof line,
                "%s%zu nodes on the CAD surfaces and %zu on its curves (%zu kept on the tessellation): %.2e off "
                "on the tessellation at most (%.2e mean), %.2e after\n",
                indent.c_str(), r.nodes_on_surfaces, r.nodes_on_curves, r.nodes_kept, r.max_distance_before,
                r.mean_distance_before, r.max_distance_after);
  out << line;
}

} // namespace ssmesh

#endif
