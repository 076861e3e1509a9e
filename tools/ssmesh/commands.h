// The subcommands of ssmesh, one translation unit each.
#ifndef SSMESH_COMMANDS_H
#define SSMESH_COMMANDS_H

#include <string>
#include <vector>

namespace ssmesh {

int run_demo(const std::vector<std::string>& args);
int run_check(const std::vector<std::string>& args);

} // namespace ssmesh

#endif
