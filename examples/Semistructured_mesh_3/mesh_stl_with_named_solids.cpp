// Meshes a user's surface: a multi-solid ASCII STL whose solids name the
// patches (`solid floor` ... `endsolid floor`, as OpenFOAM users have them).
// The viscous patches get prism layers, the others are re-triangulated to
// meet them, tetrahedra fill the rest; the mesh is checked exactly and written
// in the format its extension names (.vtu .msh .su2 .mesh) or, for a name
// ending in '/', as an OpenFOAM case.
// The data file is the gallery's box with a cylindrical hole, written by
// `ssmesh gallery "box_cylinder?resolution=24" -o box_with_cylinder.stl`.
// Usage: mesh_stl_with_named_solids IN.stl [OUT [VISCOUS_PATCH ...]]
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/make_semistructured_mesh_3.h>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  namespace P = SSM::parameters;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " IN.stl [OUT [VISCOUS_PATCH ...]]\n";
    return 2;
  }
  const std::string input = argv[1];
  const std::string output = argc > 2 ? argv[2] : "box_with_cylinder.vtu";
  std::vector<std::string> viscous(argv + (argc > 3 ? 3 : argc), argv + argc);
  if(viscous.empty())
    viscous = {"floor", "cylinder"};
  try {
    // Refuses open, non-manifold, self-intersecting or badly oriented input by name.
    const SSM::Brep<K> brep(SSM::IO::read_tagged_surface<K>(input));
    for(std::size_t s = 0; s < brep.number_of_surfaces(); ++s)
      std::cout << "patch " << brep.surface(s).name << "\n";

    const SSM::Semistructured_mesh_result<K> result = CGAL::make_semistructured_mesh_3(
      brep, P::viscous_patches(viscous).number_of_layers(6).first_layer_height(0.002).growth_ratio(1.25));

    std::cout << result.mesh.prisms().size() << " prisms, " << result.mesh.pyramids().size() << " pyramids, "
              << result.mesh.tetrahedra().size() << " tetrahedra; " << 100 * result.coverage()
              << "% of the wall faces with all their layers; valid: " << std::boolalpha << result.check.valid() << "\n";
    SSM::IO::write_mesh(output, result.mesh);
    std::cout << "wrote " << output << "\n";
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
