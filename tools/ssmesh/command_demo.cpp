// ssmesh demo: the layered box made in code, checked and written.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>

namespace ssmesh {

int run_demo(const std::vector<std::string>& args)
{
  (void)args;
  const auto mesh = CGAL::Semistructured_mesh_3::make_layered_box_mesh();
  std::cout << "layered box: " << mesh.number_of_vertices() << " vertices, " << mesh.prisms().size()
            << " prisms, " << mesh.tetrahedra().size() << " tetrahedra\n";
  return 0;
}

} // namespace ssmesh
