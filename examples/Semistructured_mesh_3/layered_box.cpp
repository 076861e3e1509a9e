// Builds a small hybrid mesh in code (prism layers on the floor of a box,
// tetrahedra above), checks it exactly and writes it for ParaView.
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>

int main()
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  SSM::Layered_box_options options;
  options.layers = 8;
  options.first_layer_height = 0.002;
  const CGAL::Hybrid_mesh_3<> mesh = SSM::make_layered_box_mesh(options);

  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  SSM::print_report(std::cout, report);
  if(!report.valid())
    return 1;
  SSM::IO::write_mesh("layered_box.vtu", mesh);
  std::cout << mesh.prisms().size() << " prisms, " << mesh.tetrahedra().size() << " tetrahedra written to layered_box.vtu\n";
  return 0;
}
