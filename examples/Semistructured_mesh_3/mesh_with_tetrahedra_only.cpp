// Pure tetrahedra with the boundary-layer resolution kept (paper section V):
// the prism layers are built and checked as usual, then each prism is split
// into three tetrahedra and each pyramid into two, the splits chosen by the
// edge-direction rule so that neighbouring cells split their shared
// quadrilateral the same way. For solvers or tools that take tetrahedra only.
// Writes SU2 by default; the extension picks the format.
// Usage: mesh_with_tetrahedra_only [GALLERY_CASE [OUT]]
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/make_semistructured_mesh_3.h>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  namespace P = SSM::parameters;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::string name = argc > 1 ? argv[1] : "transition_duct";
  const std::string output = argc > 2 ? argv[2] : name + ".su2";
  try {
    const SSM::Brep<K> brep(SSM::make_gallery_surface<K>("gallery:" + name));
    std::vector<std::string> walls; // the gallery case's walls are the viscous patches
    for(const SSM::Gallery_case& c : SSM::gallery_cases())
      if(c.name == name)
        walls = c.viscous_patches;
    const SSM::Semistructured_mesh_result<K> result = CGAL::make_semistructured_mesh_3(
      brep, P::viscous_patches(walls).number_of_layers(8).first_layer_height(0.002).tetrahedra_only(true));

    std::size_t in_layers = 0; // tetrahedra that come from prisms and pyramids
    for(const auto& t : result.mesh.tetrahedra())
      in_layers += t.region == SSM::Cell_region::boundary_layer;
    std::cout << result.mesh.tetrahedra().size() << " tetrahedra (" << in_layers << " in the layers), "
              << result.mesh.prisms().size() << " prisms, " << result.mesh.pyramids().size()
              << " pyramids; valid: " << std::boolalpha << result.check.valid() << "\n";
    SSM::IO::write_mesh(output, result.mesh);
    std::cout << "wrote " << output << "\n";
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
