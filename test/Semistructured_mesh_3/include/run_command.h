// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs an outside program (ssmesh, gmsh, OpenFOAM's tools) for a test and
// captures what it prints.

#ifndef SSM3_TEST_RUN_COMMAND_H
#define SSM3_TEST_RUN_COMMAND_H

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace ssm3_test {

struct Command_output
{
  int exit_code = -1; ///< -1 if the command could not be started or did not exit normally
  std::string text;   ///< standard output and standard error, interleaved
};

/// Runs `command` through the shell, standard error merged into standard output.
inline Command_output run_command(const std::string& command)
{
  Command_output out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if(!pipe)
    return out;
  char buffer[4096];
  while(std::fgets(buffer, sizeof buffer, pipe))
    out.text += buffer;
  const int status = pclose(pipe);
  if(status != -1 && WIFEXITED(status))
    out.exit_code = WEXITSTATUS(status);
  return out;
}

/// What `command` prints (standard output and error), whatever its exit code.
inline std::string run_and_capture(const std::string& command) { return run_command(command).text; }

} // namespace ssm3_test

#endif // SSM3_TEST_RUN_COMMAND_H
