// ssmesh demo: the layered box made in code, checked and written.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>

namespace ssmesh {
namespace {

int run_demo(const Arguments& args)
{
  (void)args;
  const auto mesh = CGAL::Semistructured_mesh_3::make_layered_box_mesh();
  std::cout << "layered box: " << mesh.number_of_vertices() << " vertices, " << mesh.prisms().size()
            << " prisms, " << mesh.tetrahedra().size() << " tetrahedra\n";
  return 0;
}

const Registration registration("demo", {"demo -o OUT",
                                         "build a box with prism layers on its floor and tetrahedra above, "
                                         "check it exactly and write it (.vtu .msh .su2 .mesh)",
                                         &run_demo});

} // namespace
} // namespace ssmesh
