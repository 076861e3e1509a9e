// Meshes a gallery geometry with tetrahedra only: a conforming surface mesh of
// every patch, its triangles as the boundary faces, then the advancing-front
// fill, which keeps them exactly. The mesh is checked exactly and written as
// an OpenFOAM case (NAME_case/constant/polyMesh) with the viscous patches as walls.
// Usage: mesh_gallery_case_with_tetrahedra [gallery:NAME?param=value&...] [EDGE_LENGTH]
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/write_OpenFOAM.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/fill_with_tetrahedra.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/interior_front.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::string spec = argc > 1 ? argv[1] : "gallery:box_cylinder";
  try {
    const SSM::Brep<K> brep(SSM::make_gallery_surface<K>(spec));
    const double edge_length = argc > 2 ? std::atof(argv[2]) : brep.bbox_diagonal() / 12;
    const SSM::Classified_surface_mesh<K> surface =
      SSM::mesh_surface(brep, SSM::parameters::target_edge_length(edge_length));

    // The surface triangles, oriented out of the fluid, are both the boundary
    // faces (with their patch) and the front the tetrahedra grow from.
    CGAL::Hybrid_mesh_3<K> mesh;
    const std::vector<std::array<SSM::Vertex_index, 3>> front = SSM::surface_front(surface, mesh);
    SSM::fill_with_tetrahedra(mesh, front);

    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    SSM::print_report(std::cout, report);
    if(!report.valid())
      return 1;
    std::string name = spec.substr(spec.find(':') + 1);
    name = name.substr(0, name.find('?'));
    SSM::IO::OpenFOAM_options options;
    for(const SSM::Gallery_case& c : SSM::gallery_cases())
      if(c.name == name)
        options.wall_patches = c.viscous_patches;
    SSM::IO::write_OpenFOAM(name + "_case", mesh, options);
    std::cout << spec << ": " << front.size() << " boundary triangles, " << mesh.tetrahedra().size()
              << " tetrahedra written to " << name << "_case/constant/polyMesh\n";
  } catch(const SSM::Error& e) { // bad specification (2) or no valid mesh (1): the message says why
    std::cerr << e.what() << "\n";
    return dynamic_cast<const SSM::Meshing_error*>(&e) ? 1 : 2;
  }
  return 0;
}
