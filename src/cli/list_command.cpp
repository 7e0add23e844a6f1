// `tvsolve list`: every registered plugin, by kind, with its settings (list_text.hpp).
#include "commands.hpp"
#include "list_text.hpp"

#include "tvsolve/builtin.hpp"

#include <iostream>

namespace tvsolve::cli {

void add_list_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd =
      app.add_subcommand("list", "list the registered problems, steppers, backends and noise models");
  cmd->callback([&exit_code] {
    std::cout << list_text(builtin_plugins());
    exit_code = 0;
  });
}

}  // namespace tvsolve::cli
