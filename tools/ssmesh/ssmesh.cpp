// ssmesh: command-line front end of Semistructured_mesh_3 (see README.md).
// Exit codes: 0 success, 1 the mesh could not be made valid or the check
// failed, 2 bad input or usage.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <iostream>
#include <string>
#include <vector>

namespace {

void print_usage(std::ostream& out)
{
  out << "usage: ssmesh COMMAND [options]\n\ncommands:\n";
  for(const auto& [name, command] : ssmesh::commands()) {
    out << "  " << command.usage << "\n";
    out << "      " << command.summary << "\n";
  }
  out << "  help\n      this text\n\nExit codes: 0 success, 1 invalid mesh or failed check, 2 bad input or usage.\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if(args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  const auto found = ssmesh::commands().find(name);
  if(found == ssmesh::commands().end()) {
    std::cerr << "ssmesh: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return 2;
  }
  try {
    return found->second.run(args);
  } catch(const CGAL::Semistructured_mesh_3::Input_error& e) {
    std::cerr << "ssmesh " << name << ": error: " << e.what() << "\n";
    return 2;
  } catch(const CGAL::Semistructured_mesh_3::Error& e) {
    std::cerr << "ssmesh " << name << ": error: " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "ssmesh " << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
