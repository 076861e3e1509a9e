// Reads a volume mesh from a Gmsh .msh file (ours or any other mesher's),
// checks it exactly and prints the check and the quality report.
// Usage: read_mesh_and_print_quality [MESH.msh]   (exit 0 valid, 1 invalid, 2 bad file)
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/read_gmsh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>

#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  namespace SSM = CGAL::Semistructured_mesh_3;
  // A hybrid box made by Gmsh: prisms on the floor, tetrahedra, pyramids under the ceiling.
  const std::string filename = argc > 1 ? argv[1] : "data/gmsh_hybrid_box.msh";

  CGAL::Hybrid_mesh_3<> mesh;
  try {
    mesh = SSM::IO::read_gmsh(filename);
  } catch(const SSM::Error& e) { // a missing or malformed file: the message says what and where
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::cout << filename << ": " << mesh.number_of_vertices() << " vertices, " << mesh.tetrahedra().size()
            << " tetrahedra, " << mesh.pyramids().size() << " pyramids, " << mesh.prisms().size() << " prisms, "
            << mesh.number_of_boundary_faces() << " boundary faces on " << mesh.number_of_patches() << " patches\n";

  // Exact validity (orientation, conformity, closed boundary, no overlap) and
  // the quality figures per cell type and per layer.
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  SSM::print_report(std::cout, report);

  // The same figures are fields of the report, for code that decides on them.
  const SSM::Quality_report& quality = report.quality;
  std::cout << "max non-orthogonality " << quality.max_non_orthogonality << " degrees, max skewness " << quality.max_skewness
            << "\n";
  return report.valid() ? 0 : 1;
}
