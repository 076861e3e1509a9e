// Meshes the gallery's box with a cylindrical hole end to end with different
// layer settings per viscous patch: the cylinder gets 8 thin layers, the
// floor a total thickness (the number of layers whose heights add up closest
// to it) from a thicker first layer. Where the two patches meet, the floor's
// stack rises to the cylinder's count by one layer per ring of nodes, so the
// layers stay conforming. Prints the per-patch layer report and writes the
// mesh as .vtu.
// Usage: per_patch_layers [OUT.vtu]
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/make_semistructured_mesh_3.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  namespace P = SSM::parameters;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::string output = argc > 1 ? argv[1] : "per_patch_layers.vtu";
  try {
    const SSM::Brep<K> brep(SSM::make_gallery_surface<K>("gallery:box_cylinder"));

    // A field left at 0 takes the global value given below.
    std::map<std::string, SSM::Layer_spec> patches;
    patches["cylinder"].number_of_layers = 8;
    patches["cylinder"].first_layer_height = 0.002;
    patches["floor"].total_thickness = 0.03;
    patches["floor"].growth_ratio = 1.3;

    const SSM::Semistructured_mesh_result<K> result = CGAL::make_semistructured_mesh_3(
      brep, P::viscous_patches(std::vector<std::string>{"floor", "cylinder"})
              .number_of_layers(5)
              .first_layer_height(0.004)
              .growth_ratio(1.2)
              .patch_layer_specs(patches)
              .target_edge_length(0.12));

    SSM::print_report(std::cout, result.layers); // per patch: its number of layers, cells kept, coverage
    std::cout << result.mesh.prisms().size() << " prisms, " << result.mesh.pyramids().size() << " pyramids, "
              << result.mesh.tetrahedra().size() << " tetrahedra; valid: " << std::boolalpha << result.check.valid()
              << "\n";
    SSM::IO::write_mesh(output, result.mesh);
    std::cout << "wrote " << output << "\n";
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
