// ssmesh gallery: lists the built-in geometries, describes one, or writes its
// reference surface as a multi-solid STL (one solid per patch).
#include "arguments.h"
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/write_tagged_stl.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ssmesh {
namespace {

namespace SSM = CGAL::Semistructured_mesh_3;

std::string number(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string joined(const std::vector<std::string>& words)
{
  std::string all;
  for(const std::string& w : words)
    all += (all.empty() ? "" : ", ") + w;
  return all;
}

void print_case(const SSM::Gallery_case& c, std::ostream& out)
{
  out << c.name << "\n    " << c.description << "\n";
  out << "    patches: " << joined(c.patch_names) << "\n";
  out << "    viscous: " << joined(c.viscous_patches) << "\n";
  if(c.edge_length > 0 || !c.patch_edge_lengths.empty() || c.first_layer_height > 0) {
    // the case's own sizing, which `ssmesh surface` and `ssmesh mesh` take unless given others
    out << "    sizing:";
    if(c.edge_length > 0)
      out << " size " << number(c.edge_length);
    for(const auto& [patch, length] : c.patch_edge_lengths)
      out << ", " << patch << " " << number(length);
    if(c.first_layer_height > 0)
      out << "; first layer height " << number(c.first_layer_height);
    out << "\n";
  }
  out << "    parameters:\n";
  for(const SSM::Gallery_parameter& p : c.parameters)
    out << "      " << p.name << " = " << number(p.default_value) << "  [" << number(p.min_value) << ", "
        << number(p.max_value) << "]  " << p.description << "\n";
}

int run_gallery(const Arguments& args)
{
  std::string spec, output;
  read_arguments(args, "gallery takes [NAME] [-o FILE.stl or -o FILE.step]", &spec, "case",
                 [&](const std::string& a, std::size_t& i, const auto& value_of) {
                   if(a != "-o" && a != "--output")
                     return false;
                   output = value_of(i);
                   return true;
                 });

  if(spec.empty()) {
    if(!output.empty())
      throw SSM::Input_error("-o needs a case: ssmesh gallery NAME[?p=v&...] -o FILE.stl");
    std::cout << "Built-in geometries (use as gallery:NAME or gallery:NAME?parameter=value&...):\n\n";
    for(const SSM::Gallery_case& c : SSM::gallery_cases()) {
      print_case(c, std::cout);
      std::cout << "\n";
    }
    return 0;
  }

  if(!output.empty() && SSM::IO::is_cad_file(output)) {
    // the case's CAD solid: planes and a cylinder, faces named after their patches (STEP, IGES); no triangles
    SSM::write_gallery_cad(spec, output);
    std::cout << "wrote " << output << " (CAD solid, faces named after their patches)\n";
    return 0;
  }
  const SSM::Tagged_surface_mesh<> surface = SSM::make_gallery_surface(spec);
  std::vector<std::size_t> faces_per_patch(surface.number_of_patches(), 0);
  for(auto f : faces(surface.mesh()))
    ++faces_per_patch[surface.patch(f)];
  std::cout << spec << ": " << surface.mesh().number_of_vertices() << " vertices, " << surface.number_of_faces()
            << " triangles\n";
  for(std::size_t p = 0; p < faces_per_patch.size(); ++p)
    std::cout << "  " << surface.patch_names()[p] << ": " << faces_per_patch[p] << " triangles\n";

  if(!output.empty()) {
    const std::string extension = output.size() >= 4 ? output.substr(output.size() - 4) : "";
    if(extension != ".stl" && extension != ".STL")
      throw SSM::Input_error("cannot write '" + output +
                             "': the gallery writes ASCII STL with one solid per patch (.stl), or the CAD solid "
                             "of a case made of CAD primitives (.step .iges .brep)");
    SSM::write_tagged_stl(output, surface);
    std::cout << "wrote " << output << "\n";
  }
  return 0;
}

const Registration registration("gallery",
                                {"gallery [NAME[?p=v&...]] [-o FILE.stl|FILE.step|FILE.iges|FILE.brep]",
                                 "list the built-in geometries with their parameters, defaults, ranges and "
                                 "viscous patches; with NAME, build it and report its patches; with -o, write "
                                 "its reference surface as multi-solid ASCII STL (one solid per patch), or as a "
                                 "CAD solid (STEP, IGES, BREP) for the cases made of a box and a cylinder "
                                 "(box_cylinder, leaned_cylinder, cylinder_slab, cylinder_near_floor, cylinder_wake)",
                                 &run_gallery});

} // namespace
} // namespace ssmesh
