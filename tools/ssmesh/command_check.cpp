// ssmesh check: exact validity check and quality report of a mesh file, ours
// or any other mesher's (Gmsh .msh 2.2 or 4.1).
#include "arguments.h"
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/read_gmsh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>

namespace ssmesh {
namespace {

namespace SSM = CGAL::Semistructured_mesh_3;

int run_check(const Arguments& args)
{
  std::string input;
  SSM::Check_options options;
  read_arguments(args, "check takes MESH.msh [--no-overlap-test] [--all-cell-pairs]", &input, "mesh file",
                 [&](const std::string& a, std::size_t&, const auto&) {
                   if(a == "--no-overlap-test")
                     options.check_overlaps = false;
                   else if(a == "--all-cell-pairs")
                     options.always_test_cell_pairs = true;
                   else
                     return false;
                   return true;
                 });
  if(input.empty())
    throw SSM::Input_error("check needs a mesh file (Gmsh .msh 2.2 or 4.1)");

  const auto start = std::chrono::steady_clock::now();
  const CGAL::Hybrid_mesh_3<> mesh = SSM::IO::read_gmsh(input);
  const auto read = std::chrono::steady_clock::now();
  std::cout << "checking " << mesh.number_of_cells() << " cells\n" << std::flush;
  options.on_phase_end = [](const char* phase, double seconds) {
    std::cout << "  " << phase << ": " << std::fixed << std::setprecision(2) << seconds << " s\n"
              << std::defaultfloat << std::flush;
  };
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh, options);
  const auto checked = std::chrono::steady_clock::now();

  std::cout << input << ": " << mesh.number_of_vertices() << " vertices, " << mesh.number_of_cells() << " cells, "
            << mesh.number_of_boundary_faces() << " boundary faces on " << mesh.number_of_patches() << " patches\n";
  SSM::print_report(std::cout, report);
  std::cout << "read " << std::chrono::duration<double>(read - start).count() << " s, checked "
            << std::chrono::duration<double>(checked - read).count() << " s\n";
  std::cout << (report.valid() ? "VALID" : "INVALID") << "\n";
  return report.valid() ? 0 : 1;
}

const Registration registration("check", {"check MESH [--no-overlap-test] [--all-cell-pairs]",
                                          "check a mesh (Gmsh .msh 2.2 or 4.1, from any tool) by exact predicates "
                                          "and print its quality report; exit 0 valid, 1 invalid; "
                                          "--all-cell-pairs also tests the pairs of vertex-disjoint cells of a mesh "
                                          "the other tests pass (they cannot meet then; slower)",
                                          &run_check});

} // namespace
} // namespace ssmesh
