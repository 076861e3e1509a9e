// Builds a small hybrid mesh in code: prism layers on the floor of a box,
// tetrahedra above, and prints what it holds.
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>

int main()
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  SSM::Layered_box_options options;
  options.layers = 8;
  options.first_layer_height = 0.002;
  const CGAL::Hybrid_mesh_3<> mesh = SSM::make_layered_box_mesh(options);

  std::cout << mesh.number_of_vertices() << " vertices, " << mesh.prisms().size() << " prisms, "
            << mesh.tetrahedra().size() << " tetrahedra, " << mesh.number_of_boundary_faces()
            << " boundary faces on " << mesh.number_of_patches() << " patches\n";
  return 0;
}
