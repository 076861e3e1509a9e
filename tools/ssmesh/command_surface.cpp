// ssmesh surface: a tagged surface file or a gallery case -> its B-rep -> a
// conforming surface mesh of all its patches, written as .vtp, .stl or .msh,
// and a summary table (patches, edges, corners, triangles, angles, distance
// to the reference).
#include "arguments.h"
#include "commands.h"
#include "options.h"

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/IO/write_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/snap_to_exact_geometry.h>
#include <CGAL/Semistructured_mesh_3/surface_mesh_quality.h>

#include <CGAL/Real_timer.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

namespace ssmesh {
namespace {

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int run_surface(const Arguments& args)
{
  std::string input, output, mesher = "mesh3";
  double size = 0, curvature_tolerance = 0;
  SSM::Brep_options brep_options;
  SSM::Tagged_surface_requirements requirements;
  SSM::IO::CAD_options cad;
  std::map<std::string, double> patch_sizes;
  Sizing_options sizing;
  std::vector<std::string> viscous;
  bool viscous_given = false;
  read_arguments(args, "surface takes INPUT -o OUT.vtp|.stl|.msh [options]; see ssmesh --help", &input, "input",
                 [&](const std::string& a, std::size_t& i, const auto& value_of) {
      if(a == "-o" || a == "--output")
        output = value_of(i);
      else if(a == "--size")
        size = positive_number(a, value_of(i));
      else if(a == "--patch-size") {
        const auto [patch, length] = parse_patch_size(value_of(i));
        patch_sizes[patch] = length;
      } else if(a == "--viscous") {
        viscous = name_list(a, value_of(i));
        viscous_given = true;
      } else if(sizing.parse(a, i, value_of)) {
        // a sizing option, taken
      } else if(a == "--curvature-tolerance")
        curvature_tolerance = positive_number(a, value_of(i));
      else if(a == "--sharp-angle")
        brep_options.sharp_angle = positive_number(a, value_of(i));
      else if(a == "--corner-angle")
        brep_options.corner_angle = positive_number(a, value_of(i));
      else if(a == "--split-angle")
        requirements.sharp_angle_for_untagged_input = positive_number(a, value_of(i));
      else if(parse_cad_option(a, i, value_of, cad)) {
        // a CAD input option, taken
      } else if(a == "--mesher") {
        mesher = value_of(i);
        if(mesher != "mesh3" && mesher != "remesh")
          throw SSM::Input_error("option --mesher takes 'mesh3' or 'remesh', not '" + mesher + "'");
      } else
        return false;
      return true;
    });
  if(input.empty())
    throw SSM::Input_error(std::string("no input: give ") + input_formats());
  if(output.empty())
    throw SSM::Input_error("no output: give -o OUT.vtp, OUT.stl or OUT.msh");

  CGAL::Real_timer timer;
  timer.start();
  const SSM::Tagged_surface_mesh<K> surface = read_input_surface(input, cad, requirements);
  const SSM::Brep<K> brep(surface, brep_options);
  const auto gallery = gallery_case_of(input);
  apply_gallery_sizing(gallery, size, patch_sizes);
  sizing.apply_gallery(gallery);
  // the walls whose gaps are refined and the patches graded from: a gallery case's viscous patches by default
  if(!viscous_given && gallery)
    viscous = gallery->viscous_patches;
  SSM::Sizing_field<K> field = sizing.template field<K>(size, patch_sizes, curvature_tolerance);
  field.bind(brep, 0, viscous);
  const auto np = SSM::parameters::sizing_field(
    field, SSM::parameters::viscous_patches(viscous, SSM::parameters::max_cells(sizing.max_cells)));
  SSM::Classified_surface_mesh<K> mesh =
    mesher == "remesh"
      ? SSM::mesh_surface(brep, SSM::parameters::surface_mesher(SSM::Isotropic_remeshing_tag(), np))
      : SSM::mesh_surface(brep, SSM::parameters::surface_mesher(SSM::Mesh_3_tag(), np));
  const SSM::Exact_geometry_report exact = SSM::snap_to_exact_geometry(brep, mesh); // CAD input
  timer.stop();

  const SSM::Surface_mesh_quality quality = SSM::measure_surface_mesh_quality(mesh, brep);
  std::cout << "surface mesh of " << input << " (" << (mesher == "remesh" ? "PMP remeshing" : "Mesh_3") << ", "
            << timer.time() << " s)\n";
  print_sizing_line(std::cout, field);
  SSM::print_surface_mesh_quality(std::cout, quality);
  print_exact_geometry(std::cout, exact, "CAD geometry: ");
  const bool valid = quality.closed && quality.manifold && !quality.self_intersecting &&
                     quality.preserved_edges == quality.edges && quality.misclassified_vertices == 0;
  if(!valid) {
    std::cerr << "ssmesh surface: the surface mesh is not valid (see the table); " << output << " not written\n";
    return 1;
  }
  SSM::IO::write_surface_mesh(output, mesh);
  std::cout << "wrote " << output << "\n";
  return 0;
}

const Registration registration("surface",
                                {"surface INPUT -o OUT [--size S] [--patch-size NAME=S ...] [--curvature-tolerance T]\n"
                                 "          [--grading R] [--grading-from P1,P2] [--refine REGION ...]\n"
                                 "          [--gap-cells N] [--viscous P1,P2] [--max-cells N]\n"
                                 "          [--mesher mesh3|remesh] [--sharp-angle A] [--corner-angle A] [--split-angle A]\n"
                                 "          [--patch NAME=ID,ID ...] [--chord-tolerance F] [--angular-tolerance A] [--unit U]",
                                 "mesh all patches of a tagged surface file (.stl .obj .ply .off .msh), a CAD file "
                                 "(.step .iges .brep; its nodes on the CAD surfaces, see ssmesh mesh) or gallery:NAME "
                                 "conformingly; write .vtp .stl or .msh and print a summary; the sizing options "
                                 "are those of ssmesh mesh (--viscous names the walls whose gaps are refined and "
                                 "graded from: a gallery case's by default)",
                                 &run_surface});

} // namespace
} // namespace ssmesh
