// Runs the `tvsolve` tool as a script would, for the tests of its commands.
#pragma once

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace tvsolve_test {

struct CliOutput {
  int code;          // exit status
  std::string text;  // stdout and stderr together
};

// `shell` runs before the tool in the same shell: a limit (`ulimit -v 1500000;`), a variable
// (`PETSC_OPTIONS='-ksp_type x'`).
inline CliOutput run_cli(const std::string& args, const std::string& shell = "") {
  const std::string command = shell + " " + std::string(TVSOLVE_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string text;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) text += buffer.data();
  return {WEXITSTATUS(pclose(pipe)), text};
}

}  // namespace tvsolve_test
