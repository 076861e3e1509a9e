// ssmesh mesh: the end-to-end command. The stages that exist so far run up to
// the prism layers: INPUT -> B-rep -> surface mesh -> quasinormals -> layers,
// written with --stop-after layers as .vtu with the normals as point data.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/IO/write_VTU.h>
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace ssmesh {
namespace {

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double number(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(value))
    throw SSM::Input_error("option " + option + " needs a number, not '" + text + "'");
  return value;
}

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

/// Prints the hooks of the layer stages as they run.
struct Progress : SSM::Layer_inflation_default_visitor
{
  void on_phase_end(const char* phase, double seconds) { std::cout << "  " << phase << ": " << seconds << " s\n"; }
};

int run_mesh(const Arguments& args)
{
  std::string input, output, stop_after;
  std::vector<std::string> viscous;
  int layers = 10;
  double first_height = 0, growth = 1.2, size = 0;
  auto value_of = [&](std::size_t& i) -> const std::string& {
    if(i + 1 >= args.size())
      throw SSM::Input_error("option " + args[i] + " needs a value");
    return args[++i];
  };
  for(std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if(a == "-o" || a == "--output")
      output = value_of(i);
    else if(a == "--viscous")
      viscous = split_names(value_of(i));
    else if(a == "--layers") {
      const double n = number(a, value_of(i));
      if(n != std::floor(n) || n < 0 || n > 1000)
        throw SSM::Input_error("option --layers needs a whole number in [0, 1000], not '" + args[i] + "'");
      layers = int(n);
    } else if(a == "--first-height") {
      first_height = number(a, value_of(i));
      if(!(first_height > 0))
        throw SSM::Input_error("option --first-height needs a positive number, not '" + args[i] + "'");
    } else if(a == "--growth") {
      growth = number(a, value_of(i));
      if(!(growth >= 1 && growth <= 5))
        throw SSM::Input_error("option --growth needs a ratio in [1, 5], not '" + args[i] + "'");
    } else if(a == "--size") {
      size = number(a, value_of(i));
      if(!(size > 0))
        throw SSM::Input_error("option --size needs a positive number, not '" + args[i] + "'");
    } else if(a == "--stop-after")
      stop_after = value_of(i);
    else if(!a.empty() && a[0] == '-')
      throw SSM::Input_error("unknown option '" + a + "'");
    else if(input.empty())
      input = a;
    else
      throw SSM::Input_error("more than one input given: '" + input + "' and '" + a + "'");
  }
  if(input.empty())
    throw SSM::Input_error("no input: give a surface file (.stl .obj .ply .off) or gallery:NAME");
  if(output.empty())
    throw SSM::Input_error("no output: give -o OUT");
  if(stop_after.empty()) {
    std::cerr << "ssmesh mesh: the full pipeline (prism checks and removal, interior tetrahedra) is not available "
                 "yet; run with --stop-after layers to get the prism layers\n";
    return 2;
  }
  if(stop_after != "layers")
    throw SSM::Input_error("--stop-after " + stop_after + ": the only stage available is 'layers'");
  if(layers == 0)
    throw SSM::Input_error("--stop-after layers with --layers 0: there are no layers to write");
  if(output.size() < 4 || output.substr(output.size() - 4) != ".vtu")
    throw SSM::Input_error("cannot write '" + output + "': --stop-after layers writes a .vtu file");

  const bool from_gallery = input.rfind("gallery:", 0) == 0;
  const SSM::Tagged_surface_mesh<K> surface =
    from_gallery ? SSM::make_gallery_surface<K>(input) : SSM::IO::read_tagged_surface<K>(input);
  if(viscous.empty()) {
    if(!from_gallery)
      throw SSM::Input_error("no viscous patch: give --viscous P1,P2,... (patch names of " + input + ")");
    const std::string name = input.substr(8, input.find('?') == std::string::npos ? std::string::npos
                                                                                   : input.find('?') - 8);
    for(const SSM::Gallery_case& c : SSM::gallery_cases())
      if(c.name == name)
        viscous = c.viscous_patches;
  }
  const SSM::Brep<K> brep(surface);
  const SSM::Classified_surface_mesh<K> surface_mesh =
    SSM::mesh_surface(brep, SSM::parameters::target_edge_length(size));
  std::cout << input << ": " << surface_mesh.number_of_faces() << " surface triangles\n";
  if(first_height == 0)
    first_height = 1e-3 * brep.bbox_diagonal();

  Progress progress;
  namespace P = SSM::parameters;
  const SSM::Layer_stack<K> stack = SSM::inflate_layers(
    brep, surface_mesh, viscous,
    P::number_of_layers(layers, P::first_layer_height(first_height, P::growth_ratio(growth)))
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
    invalid += !SSM::internal::Layer_inflation::is_valid_prism<K>(p);
  }
  std::cout << "layers: " << stack.number_of_nodes() << " nodes (" << junctions << " sliding on adjacent patches, "
            << stack.number_of_thinned_nodes << " thinned), " << stack.mesh.prisms().size() << " prisms in "
            << layers << " layers, " << invalid << " invalid (to be removed by the next stage)\n";

  // point data: the normal and the thickness of each vertex's node
  const std::size_t n = stack.number_of_nodes();
  SSM::IO::Point_data normals{"normal", 3, {}}, thickness{"thickness", 1, {}};
  for(std::size_t v = 0; v < stack.mesh.number_of_vertices(); ++v) {
    const auto& normal = stack.normals[v % n];
    normals.values.insert(normals.values.end(), {normal.x(), normal.y(), normal.z()});
    thickness.values.push_back(stack.thickness[v % n]);
  }
  SSM::IO::write_VTU(output, stack.mesh, {normals, thickness});
  std::cout << "wrote " << output << "\n";
  return invalid == 0 ? 0 : 1;
}

const Registration registration(
  "mesh", {"mesh INPUT -o OUT [--viscous P1,P2] [--layers N] [--first-height H] [--growth R] [--size S]\n"
           "          [--stop-after layers]",
           "mesh a tagged surface file or gallery:NAME; so far only up to the prism layers (--stop-after layers, "
           "written as .vtu with the normals and thickness as point data; exit 1 if a prism is invalid)",
           &run_mesh});

} // namespace
} // namespace ssmesh
