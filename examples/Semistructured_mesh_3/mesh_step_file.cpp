// Meshes a CAD file: a STEP solid whose faces carry the patch names (as CAD
// systems write them), tessellated through OpenCASCADE as the reference of
// the B-rep. The surface mesh's nodes are moved onto the exact CAD surfaces
// and curves, so the wall is the CAD wall, not its tessellation; prism layers
// grow on the viscous patches, tetrahedra fill the rest, the mesh is checked
// exactly and written in the format its extension names.
// The data file is the gallery's box with a cylindrical hole, written by
// `ssmesh gallery box_cylinder -o box_with_cylinder.step`.
// A file without names (BREP, or a STEP from a system that writes none) has a
// patch per face, face_1, face_2, ...: group them with CAD_options::patches.
// Usage: mesh_step_file IN.step [OUT [VISCOUS_PATCH ...]]
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/read_CAD.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/make_semistructured_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  namespace P = SSM::parameters;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " IN.step [OUT [VISCOUS_PATCH ...]]\n";
    return 2;
  }
  const std::string input = argv[1];
  const std::string output = argc > 2 ? argv[2] : "box_with_cylinder_from_step.vtu";
  std::vector<std::string> viscous(argv + (argc > 3 ? 3 : argc), argv + argc);
  if(viscous.empty())
    viscous = {"floor", "cylinder"};
  try {
    // The tessellation within 1e-4 of the model's size of the CAD surfaces (the default).
    SSM::IO::CAD_options options;
    options.chord_tolerance = 1e-4;
    SSM::IO::CAD_summary summary;
    const SSM::Brep<K> brep(SSM::IO::read_cad<K>(input, options, {}, nullptr, &summary));
    std::cout << input << ": " << summary.number_of_faces << " CAD faces, " << summary.number_of_edges
              << " CAD edges, " << summary.number_of_triangles << " triangles\n";
    for(std::size_t i = 0; i < summary.faces.size(); ++i)
      std::cout << "  face " << i + 1 << " -> patch " << summary.faces[i].patch << " (area " << summary.faces[i].area
                << ")\n";

    const SSM::Semistructured_mesh_result<K> result = CGAL::make_semistructured_mesh_3(
      brep, P::viscous_patches(viscous).number_of_layers(6).first_layer_height(0.002).growth_ratio(1.25));

    const SSM::Exact_geometry_report& exact = result.exact_geometry;
    std::cout << exact.nodes_on_surfaces << " nodes moved onto the CAD surfaces and " << exact.nodes_on_curves
              << " onto its curves, from up to " << exact.max_distance_before << " off (on the tessellation) to "
              << exact.max_distance_after << "\n";
    std::cout << result.mesh.prisms().size() << " prisms, " << result.mesh.pyramids().size() << " pyramids, "
              << result.mesh.tetrahedra().size() << " tetrahedra; " << 100 * result.coverage()
              << "% of the wall faces with all their layers; valid: " << std::boolalpha << result.check.valid() << "\n";
    if(!result.check.valid() || !exact.applied)
      return 1;
    SSM::IO::write_mesh(output, result.mesh);
    std::cout << "wrote " << output << "\n";
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
