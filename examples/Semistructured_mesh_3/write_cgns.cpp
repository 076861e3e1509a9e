// Builds the layered box (prism layers on its floor, tetrahedra above), checks
// it exactly and writes it as CGNS (layered_box.cgns): one unstructured zone,
// the cells by type, and per patch a section and a boundary condition named
// after it, which SU2 takes as its markers. Check the file with
//   cgnscheck layered_box.cgns
// Needs the CGNS library (Debian: libcgns-dev; link with -lcgns).
#include <CGAL/Semistructured_mesh_3/IO/write_CGNS.h>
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
  try {
    SSM::IO::write_CGNS("layered_box.cgns", mesh);
    // (SSM::IO::write_mesh("layered_box.cgns", mesh) picks the same writer from the extension.)
  } catch(const SSM::Input_error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::cout << "wrote layered_box.cgns: " << mesh.number_of_cells() << " cells (" << mesh.prisms().size()
            << " prisms in " << box.layers << " layers, " << mesh.tetrahedra().size() << " tetrahedra), "
            << mesh.number_of_boundary_faces() << " boundary faces on " << mesh.number_of_patches() << " patches\n";
  return 0;
}
