// ssmesh: command-line front end of Semistructured_mesh_3 (see README.md).
// Exit codes: 0 success, 1 the mesh could not be made valid or the check
// failed, 2 bad input or usage.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* usage = R"(usage: ssmesh COMMAND [options]

commands:
  demo -o OUT        build a box with prism layers on its floor and tetrahedra
                     above, check it and write it (.vtu .msh .su2 .mesh)
  check MESH         check a mesh (Gmsh .msh 2.2 or 4.1) exactly and print its
                     quality report; exit 0 valid, 1 invalid
  help               this text

Exit codes: 0 success, 1 invalid mesh, 2 bad input or usage.
)";

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if(args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if(command == "demo")
      return ssmesh::run_demo(args);
    if(command == "check")
      return ssmesh::run_check(args);
    std::cerr << "ssmesh: unknown command '" << command << "'\n" << usage;
    return 2;
  } catch(const CGAL::Semistructured_mesh_3::Input_error& e) {
    std::cerr << "ssmesh " << command << ": error: " << e.what() << "\n";
    return 2;
  } catch(const CGAL::Semistructured_mesh_3::Error& e) {
    std::cerr << "ssmesh " << command << ": error: " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "ssmesh " << command << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
