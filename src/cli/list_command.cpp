// `tvsolve list`: every registered plugin, by kind, with its settings (report/plugin_list.hpp),
// under headings that say how the command line names them.
#include "commands.hpp"

#include "tvsolve/report/plugin_list.hpp"

#include <iostream>

namespace tvsolve::cli {

void add_list_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd =
      app.add_subcommand("list", "list the registered problems, steppers, backends and noise models");
  cmd->callback([&exit_code] {
    report::PluginListHeadings headings;
    headings.problems = "problems (--problem NAME, settings --set KEY=VALUE)";
    headings.steppers = "steppers (--stepper NAME, gains --set KEY=VALUE)";
    headings.backends = "backends (--backend NAME, settings --set KEY=VALUE)";
    headings.disturbances = "noise models (--noise NAME:V1,V2,... with the values in this order)";
    std::cout << report::plugin_list_text(plugin_set(), headings);
    exit_code = 0;
  });
}

}  // namespace tvsolve::cli
