// ssmesh: command-line front end of Semistructured_mesh_3 (see README.md).
// Exit codes: 0 success, 1 the mesh could not be made valid or the check
// failed, 2 bad input or usage.
#include "commands.h"

#include <CGAL/Semistructured_mesh_3/Error.h>

#include <iostream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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

// The stages allocate and free arrays of hundreds of megabytes one after another. By default glibc
// maps each such array afresh and returns it to the system when it is freed, so that every stage
// pays again for the first touch of each page (on a virtual machine, microseconds per 4 KiB page).
// Keeping freed memory in the process lets the next array reuse pages already mapped: about 5 % of
// the time of a 1.9M-cell job, for a higher peak of resident memory (about 20 % here).
void keep_freed_memory_for_reuse()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);                   // large blocks from the heap, not from their own mappings
  mallopt(M_TRIM_THRESHOLD, 1 << 30);       // give memory back only past a gigabyte free at the top
  mallopt(M_TOP_PAD, 64 << 20);             // grow the heap in steps of 64 MiB
#endif
}

} // namespace

int main(int argc, char** argv)
{
  keep_freed_memory_for_reuse();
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
