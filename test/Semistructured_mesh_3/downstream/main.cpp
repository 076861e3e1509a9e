// Links the installed package like any CGAL package and uses its mesh type.
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <iostream>

int main()
{
  const CGAL::Hybrid_mesh_3<> mesh = CGAL::Semistructured_mesh_3::make_layered_box_mesh();
  std::cout << "downstream: " << mesh.prisms().size() << " prisms, " << mesh.tetrahedra().size() << " tetrahedra\n";
  return mesh.prisms().empty() || mesh.tetrahedra().empty() ? 1 : 0;
}
