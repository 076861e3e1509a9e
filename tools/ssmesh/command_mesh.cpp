// ssmesh mesh: the end-to-end command: INPUT -> B-rep -> make_semistructured_mesh_3()
// -> a checked hybrid mesh, written in the format of OUT's extension, with
// progress lines and a summary table. --stop-after surface writes the surface
// mesh; --stop-after layers the prism layers as .vtu with the normals and
// thickness as point data. Options come from the command line and from a JSON
// config (global and per-patch layer settings); the command line wins.
#include "arguments.h"
#include "commands.h"
#include "options.h"

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/IO/write_VTU.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Sizing_estimate.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>
#include <CGAL/Semistructured_mesh_3/snap_to_exact_geometry.h>
#include <CGAL/make_semistructured_mesh_3.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ssmesh {
namespace {

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<std::string> split_names(const std::string& list)
{
  std::vector<std::string> names;
  std::size_t start = 0;
  while(start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if(name.empty())
      throw SSM::Input_error("option --viscous needs patch names separated by commas, not '" + list + "'");
    names.push_back(name);
    if(comma == std::string::npos)
      break;
    start = comma + 1;
  }
  return names;
}

/// Prints the stages as they run (and the phases of the layer stage).
struct Progress : SSM::Semistructured_mesh_default_visitor
{
  void on_stage_begin(const char* stage) { std::cout << "[" << stage << "]\n" << std::flush; }
  void on_stage_end(const char* stage, double seconds)
  {
    std::cout << "[" << stage << "] done in " << std::fixed << std::setprecision(2) << seconds << " s\n"
              << std::defaultfloat << std::flush;
  }
  void on_phase_end(const char* phase, double seconds)
  {
    std::cout << "  " << phase << ": " << std::fixed << std::setprecision(2) << seconds << " s\n"
              << std::defaultfloat;
  }
  void on_retreat(std::size_t round, std::size_t stuck_faces, std::size_t deleted)
  {
    std::cout << "  retreat " << round << ": " << stuck_faces << " stuck faces, " << deleted
              << " tetrahedra deleted\n";
  }
};

/// The options of `mesh`, from the config file and then the command line.
struct Settings
{
  std::vector<std::string> viscous;
  int layers = SSM::Layer_defaults::number_of_layers;
  double first_height = 0; // 0: the library's default fraction of the bounding box diagonal
  double growth = SSM::Layer_defaults::growth_ratio;
  double size = 0; // 0: the surface mesher's default
  std::map<std::string, double> patch_sizes; // surface edge lengths by patch name
  bool tets_only = false;
  double gap_fraction = SSM::Layer_defaults::gap_fraction; // the most of a gap in front of a wall its layers may fill
  std::map<std::string, SSM::Layer_spec> patch_specs; // a field left at 0: the global value
  Sizing_options sizing;                              // grading, refinement regions, gaps, cell budget
  double transition = 0;                              // the layers' transition ratio (0: off)
  double flat_junction_angle = 30; // degrees: the layers go on past a flat junction over an apron (0: they slide)
  bool growth_given = false;
  SSM::IO::CAD_options cad; // CAD input: tessellation, unit, faces grouped into patches
};

double junction_angle(const std::string& where, double a)
{
  if(!(a >= 0 && a <= 60))
    throw SSM::Input_error(where + " needs an angle in [0, 60] degrees (0: no aprons), not " + std::to_string(a));
  return a;
}

int whole_number_of_layers(const std::string& where, double n)
{
  if(n != std::floor(n) || n < 0 || n > 1000)
    throw SSM::Input_error(where + " needs a whole number in [0, 1000], not " + std::to_string(n));
  return int(n);
}

double positive(const std::string& where, double value)
{
  if(!(value > 0) || !std::isfinite(value))
    throw SSM::Input_error(where + " needs a positive number, not " + std::to_string(value));
  return value;
}

double fraction(const std::string& where, double value)
{
  if(!(value > 0 && value < 1))
    throw SSM::Input_error(where + " needs a fraction in (0, 1), not " + std::to_string(value));
  return value;
}

double ratio(const std::string& where, double value)
{
  if(!(value >= 1 && value <= 5))
    throw SSM::Input_error(where + " needs a ratio in [1, 5], not " + std::to_string(value));
  return value;
}

/// Reads a JSON config:
/// { "viscous": ["floor", "cylinder"] (or "floor,cylinder"), "layers": 10, "first_height": 1e-3,
///   "growth": 1.2, "size": 0.05, "patch_sizes": { "cylinder": 0.02 }, "tets_only": false,
///   "patches": { "cylinder": { "first_height": 5e-4, "growth": 1.15, "layers": 12 },
///                "floor": { "thickness": 0.02 } } }
/// (per patch: "layers" or "thickness", the total height the number of layers is chosen for)
/// Unknown keys are errors naming the key.
void read_config(const std::string& file, Settings& settings)
{
  namespace pt = boost::property_tree;
  pt::ptree root;
  try {
    pt::read_json(file, root);
  } catch(const pt::json_parser_error& e) {
    throw SSM::Input_error("config " + file + ": " + e.message() + " (line " + std::to_string(e.line()) + ")");
  }
  const auto number = [&](const pt::ptree& node, const std::string& key) {
    const std::string text = node.get_value<std::string>();
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if(text.empty() || *end != '\0' || !std::isfinite(value) || !node.empty())
      throw SSM::Input_error("config " + file + ": key '" + key + "' needs a number, not '" + text + "'");
    return value;
  };
  for(const auto& [key, node] : root) {
    const std::string where = "config " + file + ": key '" + key + "'";
    if(key == "viscous") {
      settings.viscous.clear();
      if(node.empty())
        settings.viscous = split_names(node.get_value<std::string>());
      else
        for(const auto& item : node) {
          if(!item.first.empty() || !item.second.empty() || item.second.get_value<std::string>().empty())
            throw SSM::Input_error(where + " needs a list of patch names");
          settings.viscous.push_back(item.second.get_value<std::string>());
        }
    } else if(key == "layers")
      settings.layers = whole_number_of_layers(where, number(node, key));
    else if(key == "first_height")
      settings.first_height = positive(where, number(node, key));
    else if(key == "growth") {
      settings.growth = ratio(where, number(node, key));
      settings.growth_given = true;
    }
    else if(key == "size")
      settings.size = positive(where, number(node, key));
    else if(key == "patch_sizes") {
      for(const auto& [patch, value] : node) {
        if(patch.empty())
          throw SSM::Input_error(where + " needs an object of patch names and sizes");
        const std::string name = "patch_sizes." + patch;
        settings.patch_sizes[patch] = positive("config " + file + ": key '" + name + "'", number(value, name));
      }
    }
    else if(key == "gap_fraction")
      settings.gap_fraction = fraction(where, number(node, key));
    else if(key == "flat_junction_angle")
      settings.flat_junction_angle = junction_angle(where, number(node, key));
    else if(key == "refinements") {
      if(node.empty() && !node.data().empty())
        throw SSM::Input_error(where + " needs a list of regions (strings as for --refine)");
      for(const auto& item : node) {
        if(!item.first.empty() || !item.second.empty())
          throw SSM::Input_error(where + " needs a list of regions (strings as for --refine)");
        settings.sizing.refinements.push_back(
          parse_refinement("config key 'refinements'", item.second.get_value<std::string>()));
      }
      settings.sizing.refinements_given = true;
    } else if(key == "grading") {
      for(const auto& [field, value] : node) {
        const std::string name = "grading." + field;
        if(field == "ratio") {
          settings.sizing.grading = number(value, name);
          if(!(settings.sizing.grading > 1 && settings.sizing.grading <= 3))
            throw SSM::Input_error("config " + file + ": key '" + name + "' needs a ratio in (1, 3], not " +
                                   std::to_string(settings.sizing.grading));
          settings.sizing.grading_given = true;
        } else if(field == "from") {
          settings.sizing.grading_from.clear();
          if(value.empty())
            settings.sizing.grading_from = name_list("config key 'grading.from'", value.get_value<std::string>());
          else
            for(const auto& item : value)
              settings.sizing.grading_from.push_back(item.second.get_value<std::string>());
        } else
          throw SSM::Input_error("config " + file + ": unknown key '" + name + "' (grading takes ratio and from)");
      }
      if(!settings.sizing.grading_given)
        throw SSM::Input_error(where + " needs a ratio");
    } else if(key == "gap_cells") {
      settings.sizing.gap_cells = number(node, key);
      if(!(settings.sizing.gap_cells == 0 || (settings.sizing.gap_cells >= 0.5 && settings.sizing.gap_cells <= 100)))
        throw SSM::Input_error(where + " needs 0 (off) or a number in [0.5, 100]");
    } else if(key == "max_cells")
      settings.sizing.max_cells = positive(where, number(node, key));
    else if(key == "transition_ratio") {
      settings.transition = number(node, key);
      if(!(settings.transition == 0 || (settings.transition >= 0.05 && settings.transition <= 10)))
        throw SSM::Input_error(where + " needs 0 (off) or a ratio in [0.05, 10]");
    } else if(key == "tets_only") {
      const std::string text = node.get_value<std::string>();
      if(text != "true" && text != "false")
        throw SSM::Input_error(where + " needs true or false, not '" + text + "'");
      settings.tets_only = text == "true";
    } else if(key == "patches") {
      // CAD face ids of a patch: "wall": [3, 4, 7] or "wall": {"faces": [3, 4, 7], ...}
      const auto face_ids = [&](const pt::ptree& list, const std::string& patch, const std::string& name) {
        const std::string key = "config " + file + ": key '" + name + "'";
        if(list.empty())
          throw SSM::Input_error(key + " needs a list of CAD face ids");
        std::vector<int>& ids = settings.cad.patches[patch];
        for(const auto& item : list) {
          const double id = item.first.empty() && item.second.empty() ? number(item.second, name) : -1;
          if(!(id >= 1 && id <= 1e9 && id == std::floor(id)))
            throw SSM::Input_error(key + " needs a list of CAD face ids (whole numbers from 1)");
          ids.push_back(int(id));
        }
      };
      for(const auto& [patch, spec] : node) {
        if(patch.empty())
          throw SSM::Input_error(where + " needs an object of patch names");
        if(!spec.empty() && spec.front().first.empty()) { // a list: the CAD faces of the patch
          face_ids(spec, patch, "patches." + patch);
          continue;
        }
        SSM::Layer_spec& s = settings.patch_specs[patch];
        for(const auto& [field, value] : spec) {
          const std::string name = "patches." + patch + "." + field;
          const std::string key = "config " + file + ": key '" + name + "'";
          if(field == "faces")
            face_ids(value, patch, "patches." + patch + ".faces");
          else if(field == "first_height")
            s.first_layer_height = positive(key, number(value, name));
          else if(field == "growth")
            s.growth_ratio = ratio(key, number(value, name));
          else if(field == "layers") {
            s.number_of_layers = whole_number_of_layers(key, number(value, name));
            if(s.number_of_layers == 0)
              throw SSM::Input_error(key + " needs at least 1 layer (leave the patch out of viscous for none)");
          } else if(field == "thickness")
            s.total_thickness = positive(key, number(value, name));
          else
            throw SSM::Input_error("config " + file + ": unknown key '" + name +
                                   "' (a patch takes faces, first_height, growth, layers and thickness)");
        }
        if(s.number_of_layers != 0 && s.total_thickness != 0)
          throw SSM::Input_error("config " + file + ": patch '" + patch + "' gives both layers and thickness");
      }
    } else if(key == "cad") {
      for(const auto& [field, value] : node) {
        const std::string name = "cad." + field;
        const std::string key = "config " + file + ": key '" + name + "'";
        if(field == "chord_tolerance")
          settings.cad.chord_tolerance = positive(key, number(value, name));
        else if(field == "angular_tolerance")
          settings.cad.angular_tolerance = positive(key, number(value, name));
        else if(field == "unit")
          settings.cad.length_unit = value.get_value<std::string>();
        else
          throw SSM::Input_error(key + " is unknown (cad takes chord_tolerance, angular_tolerance and unit)");
      }
    } else
      throw SSM::Input_error("config " + file + ": unknown key '" + key +
                             "' (known: viscous, layers, first_height, growth, size, patch_sizes, refinements, "
                             "grading, gap_cells, gap_fraction, flat_junction_angle, max_cells, transition_ratio, "
                             "tets_only, patches, cad)");
  }
}

std::string fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

void print_summary(const SSM::Semistructured_mesh_result<K>& result)
{
  const auto& mesh = result.mesh;
  const auto& quality = result.check.quality;
  const auto row = [](const std::string& what, const std::string& value) {
    std::cout << "  " << std::left << std::setw(17) << what << value << "\n";
  };
  std::cout << "summary\n";
  row("surface", std::to_string(result.number_of_surface_triangles) + " triangles, " +
                   std::to_string(result.number_of_surface_vertices) + " vertices (estimated " +
                   SSM::approximate_count(result.estimated_surface_triangles) + " triangles, " +
                   SSM::approximate_count(result.estimated_cells) + " cells)");
  if(result.exact_geometry.applied) {
    std::ostringstream cad;
    print_exact_geometry(cad, result.exact_geometry);
    std::string text = cad.str();
    if(!text.empty() && text.back() == '\n')
      text.pop_back();
    row("CAD geometry", text);
  }
  if(result.gap_refinements > 0)
    row("gaps", std::to_string(result.gap_refinements) + " surface samples refined for gaps, down to size " +
                  fixed(result.smallest_gap_size, 5));
  if(result.viscous_patches.empty())
    row("layers", "none (tetrahedra alone)");
  else {
    std::string names;
    for(const std::string& n : result.viscous_patches)
      names += (names.empty() ? "" : ", ") + n;
    // the number of layers of each viscous patch, where they differ from the global one
    std::string counts;
    for(const auto& p : result.layers.patches)
      if(p.number_of_layers != result.number_of_layers)
        counts += (counts.empty() ? " (" : ", ") + p.name + " " + std::to_string(p.number_of_layers);
    if(!counts.empty())
      counts += ")";
    row("layers", std::to_string(result.number_of_layers) + " on " + names + counts + "; " +
                    std::to_string(result.number_of_layer_nodes) + " nodes (" +
                    std::to_string(result.number_of_thinned_nodes) + " thinned by the thickness field, " +
                    std::to_string(result.layers.number_of_thinned_nodes) + " by the checks)");
    const auto cells = result.layers.total();
    row("coverage", fixed(100 * result.coverage(), 1) + "% of " + std::to_string(result.number_of_wall_faces) +
                      " wall faces have all their layers, " + fixed(cells.partial_coverage(), 1) + "% some; " +
                      std::to_string(result.layers.removed_columns.size()) + " left bare");
    // per viscous patch: its wall faces, and how many of them no layer cell stands on
    std::string walls;
    for(const auto& p : result.layers.patches)
      walls += (walls.empty() ? "" : ", ") + p.name + " " + std::to_string(p.wall_faces) + " (" +
               fixed(p.full_coverage(), 1) + "% all layers, " +
               std::to_string(p.wall_faces - p.faces_with_some_layer) + " bare)";
    row("wall faces", walls);
    // the layers past flat junctions, on patches that are not inflated
    std::string aprons;
    for(const auto& p : result.layers.aprons)
      aprons += (aprons.empty() ? "" : ", ") + p.name + " " + std::to_string(p.wall_faces) + " faces (" +
                fixed(p.full_coverage(), 1) + "% all layers)";
    if(!aprons.empty())
      row("aprons", aprons + ", the layers tapering off past flat junctions");
    // the worst place: the wall face keeping the fewest of its prisms, and why it lost the first
    if(cells.worst_column_prisms >= 0 && cells.worst_column_prisms < cells.worst_column_inflated) {
      std::string patch;
      for(const auto& p : result.layers.patches)
        if(p.worst_column == cells.worst_column && p.worst_column_prisms == cells.worst_column_prisms)
          patch = p.name;
      row("worst place", patch + " at (" + fixed(cells.worst_column[0], 4) + ", " + fixed(cells.worst_column[1], 4) +
                           ", " + fixed(cells.worst_column[2], 4) + "): " + std::to_string(cells.worst_column_prisms) +
                           " of " + std::to_string(cells.worst_column_inflated) + " prisms kept, first lost to " +
                           SSM::column_loss_name(cells.worst_column_reason));
    }
    row("prism checks", std::to_string(cells.prisms_kept) + " of " + std::to_string(cells.prisms_inflated) +
                          " prisms kept, " + std::to_string(cells.pyramids) + " pyramids and " +
                          std::to_string(cells.tetrahedra) + " tetrahedra from collapses, " +
                          std::to_string(cells.total_removed()) + " removed (" +
                          std::to_string(result.layers.number_of_rounds) + " rounds)");
    std::string patches;
    for(const auto& r : result.retriangulated_patches)
      patches += (patches.empty() ? "" : ", ") + r.patch + " (" +
                 (r.pieces > 1 ? std::to_string(r.pieces) + " pieces, " : std::string()) +
                 (r.parameterised_pieces > 0 ? std::to_string(r.parameterised_pieces) + " curved, " : std::string()) +
                 std::to_string(r.new_triangles) + " triangles, min angle " + fixed(r.min_angle_before, 1) + " -> " +
                 fixed(r.min_angle_after, 1) + " deg)";
    row("re-triangulated", patches.empty() ? std::string("none") : patches);
    const auto& t = result.layer_transition;
    if(t.count > 0)
      row("transition", "last layer height / tetrahedron size on the top faces: min " + fixed(t.min, 2) + ", mean " +
                          fixed(t.mean, 2) + ", max " + fixed(t.max, 2) + " (" + std::to_string(t.count) + " faces)");
  }
  const auto& f = result.fill;
  if(f.number_of_tetrahedra > 0) {
    row("fill", std::to_string(f.number_of_tetrahedra) + " tetrahedra, " + std::to_string(f.number_of_postponements) +
                  " postponements, " + std::to_string(f.number_of_retreats) + " retreats, " +
                  std::to_string(f.number_of_pocket_fills) + " pocket fills");
  }
  row("cells", std::to_string(mesh.prisms().size()) + " prisms, " + std::to_string(mesh.pyramids().size()) +
                 " pyramids, " + std::to_string(mesh.tetrahedra().size()) + " tetrahedra (" +
                 std::to_string(mesh.number_of_vertices()) + " vertices)");
  for(SSM::Cell_type type : {SSM::Cell_type::prism, SSM::Cell_type::pyramid, SSM::Cell_type::tetrahedron}) {
    const auto& q = quality.of(type);
    if(q.count == 0)
      continue;
    row(std::string("  ") + SSM::to_string(type),
        "dihedral " + fixed(q.dihedral_angle.min, 1) + " - " + fixed(q.dihedral_angle.max, 1) +
          " deg, aspect ratio max " + fixed(q.aspect_ratio.max, 1));
  }
  row("faces", "non-orthogonality max " + fixed(quality.max_non_orthogonality, 1) + " deg (mean " +
                 fixed(quality.average_non_orthogonality, 1) + "), skewness max " + fixed(quality.max_skewness, 2));
  std::string times;
  for(const auto& t : result.stage_times)
    times += t.stage + " " + fixed(t.seconds, 2) + ", ";
  row("time (s)", times + "total " + fixed(result.total_seconds(), 2));
  row("check", result.check.valid() ? "valid (exact)" : "INVALID");
}

int write_layers(const SSM::Brep<K>& brep, const SSM::Classified_surface_mesh<K>& surface_mesh,
                 const Settings& settings, const std::string& output)
{
  if(settings.layers == 0)
    throw SSM::Input_error("--stop-after layers with --layers 0: there are no layers to write");
  if(output.size() < 4 || output.substr(output.size() - 4) != ".vtu")
    throw SSM::Input_error("cannot write '" + output + "': --stop-after layers writes a .vtu file");
  Progress progress;
  namespace P = SSM::parameters;
  SSM::Layer_stack<K> stack = SSM::inflate_layers(
    brep, surface_mesh, settings.viscous,
    P::number_of_layers(settings.layers)
      .first_layer_height(settings.first_height)
      .growth_ratio(settings.growth)
      .patch_layer_specs(settings.patch_specs)
      .gap_fraction(settings.gap_fraction)
      .flat_junction_angle(settings.flat_junction_angle)
      .visitor(std::ref(progress)));

  std::size_t junctions = 0;
  for(const auto& j : stack.junctions)
    junctions += j.kind != SSM::Junction_kind::none;
  // every prism judged exactly as check_mesh() does: all tetrahedra of all admissible splits positive
  std::size_t invalid = 0;
  for(const auto& prism : stack.mesh.prisms()) {
    std::array<const K::Point_3*, 6> p;
    for(std::size_t k = 0; k < 6; ++k)
      p[k] = &stack.mesh.point(prism.vertices[k]);
    invalid += !SSM::is_valid_cell<6, K>(p);
  }
  std::cout << "layers: " << stack.number_of_nodes() << " nodes (" << junctions << " sliding on adjacent patches, "
            << stack.number_of_thinned_nodes << " thinned), " << stack.mesh.prisms().size() << " prisms in "
            << stack.number_of_layers << " layers (" << stack.mesh.pyramids().size() << " pyramids and "
            << stack.mesh.tetrahedra().size() << " tetrahedra where the patches' numbers differ), " << invalid
            << " invalid prisms before the prism checks\n";
  const SSM::Prism_layer_report layer_report = SSM::remove_invalid_prisms(stack, brep, surface_mesh);
  SSM::print_report(std::cout, layer_report);

  // point data: the normal and the thickness of each vertex's node (the checks renumbered the vertices)
  const std::size_t n = stack.number_of_nodes();
  std::vector<std::size_t> node_of_vertex(stack.mesh.number_of_vertices());
  for(std::size_t v = 0; v < layer_report.new_vertex_index.size(); ++v)
    if(layer_report.new_vertex_index[v] >= 0)
      node_of_vertex[std::size_t(layer_report.new_vertex_index[v])] = v % n;
  SSM::IO::Point_data normals{"normal", 3, {}}, thickness{"thickness", 1, {}};
  for(std::size_t node : node_of_vertex) {
    const auto& normal = stack.normals[node];
    normals.values.insert(normals.values.end(), {normal.x(), normal.y(), normal.z()});
    thickness.values.push_back(stack.thickness[node]);
  }
  // cell data: what each wall face kept (its face and the cells of its column), bare wall faces included
  CGAL::Hybrid_mesh_3<K> mesh = stack.mesh;
  const auto& surface = surface_mesh.mesh();
  std::vector<std::int64_t> vertex_of_node(n, -1);
  for(std::size_t node = 0; node < n; ++node)
    vertex_of_node[node] = layer_report.new_vertex_index[node];
  std::map<std::array<std::int64_t, 3>, std::size_t> column_of_wall; // sorted vertices of a wall face
  std::vector<bool> bare(stack.surface_face_of_column.size(), false);
  for(std::size_t c : layer_report.removed_columns)
    bare[c] = true;
  for(std::size_t c = 0; c < stack.surface_face_of_column.size(); ++c) {
    const auto f = SSM::Classified_surface_mesh<K>::face_descriptor(
      SSM::Classified_surface_mesh<K>::Mesh::size_type(stack.surface_face_of_column[c]));
    std::array<std::int64_t, 3> wall;
    std::size_t i = 0;
    for(auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      const std::size_t node = std::size_t(stack.node_of_surface_vertex[std::size_t(v)]);
      if(vertex_of_node[node] < 0) { // a node of bare columns only: put back for its wall faces
        vertex_of_node[node] = std::int64_t(mesh.add_vertex(surface.point(v)));
        normals.values.insert(normals.values.end(), {0., 0., 0.});
        thickness.values.push_back(0);
      }
      wall[i++] = vertex_of_node[node];
    }
    if(bare[c])
      mesh.add_boundary_triangle(SSM::Vertex_index(wall[0]), SSM::Vertex_index(wall[1]), SSM::Vertex_index(wall[2]),
                                 surface_mesh.patch(f));
    std::sort(wall.begin(), wall.end());
    column_of_wall[wall] = c;
  }
  // a layer cell's column: the wall face of its nodes (the vertices at layer 0 of the nodes of its vertices)
  std::vector<std::int64_t> wall_vertex(mesh.number_of_vertices(), -1);
  for(std::size_t v = 0; v < layer_report.new_vertex_index.size(); ++v)
    if(layer_report.new_vertex_index[v] >= 0)
      wall_vertex[std::size_t(layer_report.new_vertex_index[v])] = vertex_of_node[v % n];
  for(std::size_t node = 0; node < n; ++node)
    wall_vertex[std::size_t(vertex_of_node[node])] = vertex_of_node[node];
  SSM::IO::Cell_data kept{"wall_prisms_kept", 1, {}}, fraction{"wall_coverage", 1, {}}, loss{"first_loss", 1, {}};
  auto none = [&] { // an element of no wall face's column
    kept.values.push_back(-1), fraction.values.push_back(-1), loss.values.push_back(-1);
  };
  auto add = [&](const auto& vertices) {
    std::array<std::int64_t, 3> wall{{-1, -1, -1}};
    std::size_t count = 0;
    for(SSM::Vertex_index v : vertices) {
      const std::int64_t w = wall_vertex[std::size_t(v)];
      if(count < 3 && std::find(wall.begin(), wall.begin() + std::ptrdiff_t(count), w) == wall.begin() + std::ptrdiff_t(count))
        wall[count++] = w;
    }
    std::sort(wall.begin(), wall.end());
    const auto it = column_of_wall.find(wall);
    if(count != 3 || it == column_of_wall.end() || layer_report.columns.empty())
      return none();
    const SSM::Column_coverage& column = layer_report.columns[it->second];
    kept.values.push_back(column.prisms_kept);
    fraction.values.push_back(column.prisms_inflated > 0 ? double(column.prisms_kept) / column.prisms_inflated : 1.0);
    loss.values.push_back(column.reason);
  };
  for(const auto& t : mesh.tetrahedra())
    add(t.vertices);
  for(const auto& t : mesh.pyramids())
    add(t.vertices);
  for(const auto& t : mesh.prisms())
    add(t.vertices);
  for(const auto& t : mesh.boundary_triangles())
    if(t.patch == stack.top_patch) // a top face has the nodes of its wall face too
      none();
    else
      add(t.vertices);
  for(std::size_t q = 0; q < mesh.boundary_quadrilaterals().size(); ++q)
    none();
  SSM::IO::write_VTU(output, mesh, {normals, thickness}, {kept, fraction, loss});
  std::cout << "wrote " << output << " (cell data wall_prisms_kept, wall_coverage and first_loss on the wall faces "
            << "and their cells; first_loss:";
  for(std::size_t r = 0; r < SSM::number_of_prism_removal_reasons; ++r)
    std::cout << ' ' << r << ' ' << SSM::to_string(SSM::Prism_removal_reason(r));
  std::cout << ", -1 none)\n";
  return 0;
}

int run_mesh(const Arguments& args)
{
  std::string input, output, stop_after, config;
  SSM::IO::Write_options write_options; // --vtu ascii|binary|compressed
  // the command-line options, applied over the config
  std::vector<std::function<void(Settings&)>> overrides;
  read_arguments(args, "mesh takes INPUT -o OUT [options]; see ssmesh --help", &input, "input",
                 [&](const std::string& a, std::size_t& i, const auto& value_of) {
      if(a == "-o" || a == "--output")
        output = value_of(i);
      else if(a == "--vtu") {
        const std::string encoding = value_of(i);
        if(encoding != "ascii" && encoding != "binary" && encoding != "compressed")
          throw SSM::Input_error("option --vtu needs ascii, binary or compressed, not '" + encoding + "'");
        write_options.vtu_encoding = encoding == "ascii"    ? SSM::IO::VTU_encoding::ascii
                                     : encoding == "binary" ? SSM::IO::VTU_encoding::binary
                                                            : SSM::IO::VTU_encoding::compressed;
      } else if(a == "--viscous") {
        const auto names = split_names(value_of(i));
        overrides.push_back([names](Settings& s) { s.viscous = names; });
      } else if(a == "--layers") {
        const int n = whole_number_of_layers("option --layers", number(a, value_of(i)));
        overrides.push_back([n](Settings& s) { s.layers = n; });
      } else if(a == "--first-height") {
        const double h = positive("option --first-height", number(a, value_of(i)));
        overrides.push_back([h](Settings& s) { s.first_height = h; });
      } else if(a == "--growth") {
        const double r = ratio("option --growth", number(a, value_of(i)));
        overrides.push_back([r](Settings& s) {
          s.growth = r;
          s.growth_given = true;
        });
      } else if(a == "--grading" || a == "--grading-from" || a == "--refine" || a == "--gap-cells" ||
                a == "--max-cells") {
        Sizing_options given;
        given.parse(a, i, value_of);
        overrides.push_back([a, given](Settings& s) {
          if(a == "--grading") {
            s.sizing.grading = given.grading;
            s.sizing.grading_given = true;
          } else if(a == "--grading-from")
            s.sizing.grading_from = given.grading_from;
          else if(a == "--refine") {
            s.sizing.refinements.insert(s.sizing.refinements.end(), given.refinements.begin(), given.refinements.end());
            s.sizing.refinements_given = true;
          } else if(a == "--gap-cells")
            s.sizing.gap_cells = given.gap_cells;
          else
            s.sizing.max_cells = given.max_cells;
        });
      } else if(a == "--transition-ratio") {
        const double q = number(a, value_of(i));
        if(!(q == 0 || (q >= 0.05 && q <= 10)))
          throw SSM::Input_error("option --transition-ratio needs 0 (off) or a ratio in [0.05, 10], not " +
                                 std::to_string(q));
        overrides.push_back([q](Settings& s) { s.transition = q; });
      } else if(a == "--size") {
        const double h = positive("option --size", number(a, value_of(i)));
        overrides.push_back([h](Settings& s) { s.size = h; });
      } else if(a == "--patch-size") {
        const auto size = parse_patch_size(value_of(i));
        overrides.push_back([size](Settings& s) { s.patch_sizes[size.first] = size.second; });
      } else if(a == "--gap-fraction") {
        const double f = fraction("option --gap-fraction", number(a, value_of(i)));
        overrides.push_back([f](Settings& s) { s.gap_fraction = f; });
      } else if(a == "--flat-junction-angle") {
        const double angle = junction_angle("option --flat-junction-angle", number(a, value_of(i)));
        overrides.push_back([angle](Settings& s) { s.flat_junction_angle = angle; });
      } else if(a == "--tets-only")
        overrides.push_back([](Settings& s) { s.tets_only = true; });
      else if(SSM::IO::CAD_options given; parse_cad_option(a, i, value_of, given))
        overrides.push_back([given, a](Settings& s) {
          if(a == "--patch")
            for(const auto& [patch, ids] : given.patches)
              s.cad.patches[patch].insert(s.cad.patches[patch].end(), ids.begin(), ids.end());
          else if(a == "--chord-tolerance")
            s.cad.chord_tolerance = given.chord_tolerance;
          else if(a == "--angular-tolerance")
            s.cad.angular_tolerance = given.angular_tolerance;
          else
            s.cad.length_unit = given.length_unit;
        });
      else if(a == "--config")
        config = value_of(i);
      else if(a == "--stop-after")
        stop_after = value_of(i);
      else
        return false;
      return true;
    });
  if(input.empty())
    throw SSM::Input_error(std::string("no input: give ") + input_formats());
  if(output.empty())
    throw SSM::Input_error("no output: give -o OUT");
  if(!stop_after.empty() && stop_after != "surface" && stop_after != "layers")
    throw SSM::Input_error("--stop-after " + stop_after + ": the stages to stop after are 'surface' and 'layers'");

  Settings settings;
  bool viscous_from_config = false;
  if(!config.empty()) {
    read_config(config, settings);
    viscous_from_config = !settings.viscous.empty();
  }
  bool viscous_given = viscous_from_config;
  for(std::size_t i = 0; i < args.size(); ++i)
    viscous_given = viscous_given || args[i] == "--viscous";
  for(const auto& apply : overrides)
    apply(settings);

  const SSM::Tagged_surface_mesh<K> surface = read_input_surface(input, settings.cad);
  // a gallery case's own viscous patches and sizing, where the user gave none
  const std::optional<SSM::Gallery_case> gallery = gallery_case_of(input);
  if(!viscous_given && gallery)
    settings.viscous = gallery->viscous_patches;
  apply_gallery_sizing(gallery, settings.size, settings.patch_sizes);
  if(settings.first_height == 0 && gallery)
    settings.first_height = gallery->first_layer_height;
  if(!settings.growth_given && gallery && gallery->growth_ratio > 0)
    settings.growth = gallery->growth_ratio;
  settings.sizing.apply_gallery(gallery);
  const SSM::Brep<K> brep(surface);
  if(settings.first_height == 0)
    settings.first_height = SSM::Layer_defaults::first_layer_height_fraction * brep.bbox_diagonal();
  if(settings.size == 0)
    settings.size = brep.bbox_diagonal() / SSM::Sizing_defaults::edges_per_diagonal;
  namespace P = SSM::parameters;
  // the one sizing field of every stage, bound once (its gap rays are cast here)
  SSM::Sizing_field<K> field = settings.sizing.field<K>(settings.size, settings.patch_sizes);
  field.bind(brep, 0, settings.layers > 0 ? settings.viscous : std::vector<std::string>());
  print_sizing_line(std::cout, field);

  if(stop_after == "surface" || stop_after == "layers") {
    SSM::Classified_surface_mesh<K> surface_mesh = SSM::mesh_surface(
      brep, P::sizing_field(field).viscous_patches(settings.viscous).max_cells(settings.sizing.max_cells));
    std::cout << input << ": " << surface_mesh.number_of_faces() << " surface triangles\n";
    print_exact_geometry(std::cout, SSM::snap_to_exact_geometry(brep, surface_mesh), "CAD geometry: ");
    if(stop_after == "layers") {
      if(settings.viscous.empty())
        throw SSM::Input_error("--stop-after layers: no viscous patch; give --viscous P1,P2,... (patch names of " +
                               input + ")");
      return write_layers(brep, surface_mesh, settings, output);
    }
    SSM::IO::write_surface_mesh(output, surface_mesh);
    std::cout << "wrote " << output << "\n";
    return 0;
  }

  if(settings.viscous.empty() || settings.layers == 0)
    std::cout << input << ": no viscous patch, tetrahedra alone\n";
  {
    // long work is announced: what the sizes are expected to make (the pipeline refuses it above --max-cells)
    const SSM::Sizing_estimate estimate = SSM::estimate_sizing(brep, field);
    std::cout << "sizing: about " << SSM::approximate_count(estimate.surface_triangles)
              << " surface triangles and " << SSM::approximate_count(estimate.tetrahedra)
              << " tetrahedra expected (budget " << SSM::approximate_count(settings.sizing.max_cells)
              << " cells)\n"
              << std::flush;
  }
  Progress progress;
  const SSM::Semistructured_mesh_result<K> result = CGAL::make_semistructured_mesh_3(
    brep, P::viscous_patches(settings.viscous)
            .number_of_layers(settings.layers)
            .first_layer_height(settings.first_height)
            .growth_ratio(settings.growth)
            .patch_layer_specs(settings.patch_specs)
            .sizing_field(field)
            .max_cells(settings.sizing.max_cells)
            .layer_transition_ratio(settings.transition)
            .tetrahedra_only(settings.tets_only)
            .gap_fraction(settings.gap_fraction)
            .flat_junction_angle(settings.flat_junction_angle)
            .visitor(std::ref(progress)));
  // what the layers achieved, per patch: cells kept and removed by reason, coverage, thickness, worst quality
  if(!result.viscous_patches.empty())
    SSM::print_report(std::cout, result.layers);
  print_summary(result);
  SSM::IO::write_mesh(output, result.mesh, write_options);
  std::cout << "wrote " << output << "\n";
  return 0;
}

const Registration registration(
  "mesh", {"mesh INPUT -o OUT [--viscous P1,P2] [--layers N] [--first-height H] [--growth R] [--size S]\n"
           "          [--patch NAME=ID,ID ...] [--chord-tolerance F] [--angular-tolerance A] [--unit U]\n"
           "          [--patch-size NAME=S ...] [--grading R] [--grading-from P1,P2] [--refine REGION ...]\n"
           "          [--gap-cells N] [--gap-fraction F] [--flat-junction-angle A] [--max-cells N] [--transition-ratio Q]\n"
           "          [--tets-only] [--config FILE.json]\n"
           "          [--stop-after surface|layers] [--vtu ascii|binary|compressed]\n"
           "          REGION: box:X0,Y0,Z0,X1,Y1,Z1:SIZE | sphere:X,Y,Z,R:SIZE | cylinder:X0,Y0,Z0,X1,Y1,Z1,R:SIZE |\n"
           "                  wake:PATCH:DX,DY,DZ,LENGTH:SIZE[:RATE]",
           "mesh a tagged surface file, a CAD file (STEP, IGES, BREP: --patch groups its faces by id, "
           "--chord-tolerance F is its tessellation's distance to the CAD surfaces as a fraction of the model's "
           "size, 1e-4 by default; its nodes are moved onto the CAD surfaces) or gallery:NAME end to end: prism layers on the viscous patches (a gallery "
           "case's by default, with its sizing if it has one), tetrahedra elsewhere, checked exactly before it is written (.vtu .msh .su2 .mesh .cgns); "
           "no viscous patch or --layers 0: tetrahedra alone; --tets-only splits the prisms; the JSON config gives "
           "viscous, layers, first_height, growth, size, patch_sizes {NAME: S}, refinements [REGION, ...], "
           "grading {ratio, from}, gap_cells, max_cells, transition_ratio, tets_only and per-patch "
           "{faces, first_height, growth, layers or thickness} (a list of CAD face ids alone groups them), cad "
           "{chord_tolerance, angular_tolerance, unit}; --grading R grades the size from the viscous patches "
           "(or --grading-from), --refine adds a region, --gap-cells N gives gaps between walls N cells across "
           "(3 by default, 0: off), --flat-junction-angle A continues the layers over an apron of a patch that is not "
           "inflated where a viscous patch meets it flat within A degrees (30 by default, 0: they slide on it), "
           "--transition-ratio Q makes the last layer Q times the tetrahedra's size; "
           "sizes estimated to make more than --max-cells cells (5e7) are refused before meshing; a .vtu is "
           "binary (zlib-compressed) above 200,000 cells and faces, text below, unless --vtu says; "
           "exit 1 if no valid mesh could be made",
           &run_mesh});

} // namespace
} // namespace ssmesh
