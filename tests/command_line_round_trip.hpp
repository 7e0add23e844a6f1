// An experiment sent through the command line as a user types it: written by
// command_line_of, parsed by `tvsolve run`'s own flags, resolved as the CLI resolves them.
#pragma once

#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/run_description.hpp"

#include <string>
#include <vector>

namespace tvsolve_test {

inline tvsolve::Experiment through_command_line(const tvsolve::Experiment& e) {
  CLI::App app("tvsolve");
  CLI::App* cmd = app.add_subcommand("run");
  tvsolve::cli::RunFlags flags;
  flags.add_to(*cmd, true);
  flags.settings.add_to(*cmd, tvsolve::builtin_plugins());
  std::vector<std::string> args = tvsolve::command_line_of(e);
  args.insert(args.begin(), "run");
  std::vector<const char*> argv = {"tvsolve"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return flags.resolve(tvsolve::builtin_plugins(), *cmd);
}

}  // namespace tvsolve_test
