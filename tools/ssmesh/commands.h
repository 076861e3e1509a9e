// The subcommands of ssmesh, one translation unit each. Each command_*.cpp
// registers itself with a static `Registration`, so adding a command is adding
// a file (CMake picks up command_*.cpp).
#ifndef SSMESH_COMMANDS_H
#define SSMESH_COMMANDS_H

#include <map>
#include <string>
#include <vector>

namespace ssmesh {

using Arguments = std::vector<std::string>;

struct Command
{
  std::string usage;    ///< e.g. "check MESH"
  std::string summary;  ///< one or more lines for `ssmesh help`
  int (*run)(const Arguments& args) = nullptr; ///< returns the exit code; throws Semistructured_mesh_3 errors
};

/// All registered commands by name (sorted, so `help` is stable).
inline std::map<std::string, Command>& commands()
{
  static std::map<std::string, Command> all;
  return all;
}

struct Registration
{
  Registration(const std::string& name, Command command) { commands()[name] = std::move(command); }
};

} // namespace ssmesh

#endif
