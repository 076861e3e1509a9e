// ssmesh's input: a gallery case, a tagged surface file or a CAD file read
// through the CAD component (its summary printed), in one translation unit.
#include "options.h"

#include <CGAL/Semistructured_mesh_3/IO/read_CAD.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace ssmesh {

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

/// The CAD faces by id, with what tells them apart: the ids --patch takes.
void print_cad_faces(const SSM::IO::CAD_summary& summary)
{
  const std::size_t shown = 40;
  if(summary.faces.empty())
    return;
  std::size_t width = 4;
  for(const auto& face : summary.faces)
    width = std::max({width, face.name.size(), face.patch.size()});
  char line[600];
  std::snprintf(line, sizeof line, "  %8s  %-*s  %-*s  %9s  %11s  %s\n", "CAD face", int(width), "name", int(width),
                "patch", "triangles", "area", "centroid");
  std::cout << line;
  for(std::size_t i = 0; i < summary.faces.size() && i < shown; ++i) {
    const auto& f = summary.faces[i];
    std::snprintf(line, sizeof line, "  %8zu  %-*s  %-*s  %9zu  %11.5g  (%.5g, %.5g, %.5g)\n", i + 1, int(width),
                  f.name.empty() ? "-" : f.name.c_str(), int(width), f.patch.c_str(), f.triangles, f.area,
                  f.centroid[0], f.centroid[1], f.centroid[2]);
    std::cout << line;
  }
  if(summary.faces.size() > shown)
    std::cout << "  ... and " << summary.faces.size() - shown << " more faces\n";
}

} // namespace

SSM::Tagged_surface_mesh<K> read_input_surface(const std::string& input, const SSM::IO::CAD_options& cad,
                                               const SSM::Tagged_surface_requirements& requirements)
{
  if(input.rfind("gallery:", 0) == 0)
    return SSM::make_gallery_surface<K>(input);
  if(!SSM::IO::is_cad_file(input)) {
    if(!cad.patches.empty())
      throw SSM::Input_error(input + ": --patch groups the faces of a CAD file (.step .iges .brep); a tagged surface "
                                     "names its patches itself");
    return SSM::IO::read_tagged_surface<K>(input, requirements);
  }
  SSM::IO::CAD_summary summary;
  SSM::Tagged_surface_mesh<K> surface;
  try {
    surface = SSM::IO::read_cad<K>(input, cad, requirements, nullptr, &summary);
  } catch(const SSM::Input_error&) {
    print_cad_faces(summary); // which CAD face the message names
    throw;
  }
  char line[300];
  std::snprintf(line, sizeof line,
                "%s: %s%s%s, %zu solid%s, %zu faces (%zu named), %zu edges: %zu triangles within %.2e of the CAD "
                "surfaces, %zu patches\n",
                input.c_str(), summary.format.c_str(), summary.length_unit.empty() ? "" : " in ",
                summary.length_unit.c_str(), summary.number_of_solids, summary.number_of_solids == 1 ? "" : "s",
                summary.number_of_faces, summary.number_of_named_faces, summary.number_of_edges,
                summary.number_of_triangles, summary.chord_tolerance, surface.number_of_patches());
  std::cout << line;
  print_cad_faces(summary);
  return surface;
}

} // namespace ssmesh
