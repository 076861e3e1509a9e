// ssmesh demo: the layered box made in code, checked exactly and written.
#include "arguments.h"
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>
#include <string>

namespace ssmesh {
namespace {

namespace SSM = CGAL::Semistructured_mesh_3;

double number_value(const std::string& option, const std::string& text)
{
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if(used == text.size())
      return value;
  } catch(const std::exception&) {
  }
  throw SSM::Input_error("option " + option + ": '" + text + "' is not a number");
}

int run_demo(const Arguments& args)
{
  std::string output = "layered_box.vtu";
  SSM::Layered_box_options box;
  read_arguments(args, "demo takes -o OUT, --layers N, --first-height H, --growth R", nullptr, nullptr,
                 [&](const std::string& a, std::size_t& i, const auto& value_of) {
                   if(a == "-o" || a == "--output")
                     output = value_of(i);
                   else if(a == "--layers") {
                     const double n = number_value(a, value_of(i));
                     if(n != int(n) || n < 0 || n > 100)
                       throw SSM::Input_error("option --layers: must be a whole number in [0, 100]");
                     box.layers = int(n);
                   } else if(a == "--first-height")
                     box.first_layer_height = number_value(a, value_of(i));
                   else if(a == "--growth")
                     box.growth_ratio = number_value(a, value_of(i));
                   else
                     return false;
                   return true;
                 });
  const auto mesh = SSM::make_layered_box_mesh(box);
  // Never write a mesh that fails the exact check.
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  SSM::print_report(std::cout, report);
  if(!report.valid())
    throw SSM::Meshing_error("the layered box failed the exact check; nothing written");
  SSM::IO::write_mesh(output, mesh);
  std::cout << "layered box " << box.length_x << " x " << box.length_y << " x " << box.length_z << ": "
            << mesh.number_of_vertices() << " vertices, " << mesh.prisms().size() << " prisms in " << box.layers
            << " layers, " << mesh.tetrahedra().size() << " tetrahedra, " << mesh.number_of_boundary_faces()
            << " boundary faces on " << mesh.number_of_patches() << " patches\n";
  std::cout << "wrote " << output << "\n";
  return 0;
}

const Registration registration("demo", {"demo [-o OUT] [--layers N] [--first-height H] [--growth R]",
                                         "build a box with prism layers on its floor and tetrahedra above, "
                                         "check it exactly and write it (.vtu .msh .su2 .mesh .cgns, or a folder: OpenFOAM)",
                                         &run_demo});

} // namespace
} // namespace ssmesh
