// Builds the layered box (prism layers on its floor, tetrahedra above), checks
// it exactly and writes it as an OpenFOAM case: layered_box_case/constant/polyMesh
// with the floor as a wall, and a minimal system/ so that
//   checkMesh -case layered_box_case
// runs on it as it is.
#include <CGAL/Semistructured_mesh_3/IO/write_OpenFOAM.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>

int main()
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  SSM::Layered_box_options box;
  box.layers = 10;
  box.first_layer_height = 1e-3;
  box.growth_ratio = 1.3;
  const CGAL::Hybrid_mesh_3<> mesh = SSM::make_layered_box_mesh(box);

  // Never hand a solver a mesh that fails the exact check.
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  if(!report.valid()) {
    SSM::print_report(std::cerr, report);
    return 1;
  }

  // Patches floor, ceiling, inlet, outlet, front, back: the floor is the viscous wall.
  SSM::IO::OpenFOAM_options options;
  options.wall_patches = {"floor"};
  SSM::IO::write_OpenFOAM("layered_box_case", mesh, options);
  // (SSM::IO::write_mesh("layered_box_case/", mesh) picks the same writer from the trailing slash.)

  std::cout << "wrote layered_box_case/constant/polyMesh: " << mesh.number_of_cells() << " cells ("
            << mesh.prisms().size() << " prisms in " << box.layers << " layers, " << mesh.tetrahedra().size()
            << " tetrahedra), " << mesh.number_of_boundary_faces() << " boundary faces\n";
  return 0;
}
