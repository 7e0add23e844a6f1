// The exit statuses of the tvsolve tool: a run's (process_exit_code, simulate.hpp) and the
// tool's own, in the one table that `tvsolve --help` and docs/cli.md show
// (tests/test_cli_help.cpp compares them).
#pragma once

#include <string>
#include <vector>

namespace tvsolve {

// An output could not be written (a full disk, a closed stdout).
constexpr int kExitOutputError = 1;
// Bad input: usage, a file, a value.
constexpr int kExitBadInput = 2;

struct ExitCode {
  int code;
  std::string meaning;
};
// Every exit status of the tool, in order, with what it means.
const std::vector<ExitCode>& exit_codes();

}  // namespace tvsolve
