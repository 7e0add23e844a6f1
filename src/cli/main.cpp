// tvsolve: solve time-varying equations f(x, t) = 0 under noise, from the command line.
#include "commands.hpp"
#include "run_outputs.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace tvsolve::cli;
  CLI::App app{"tvsolve: Newton-type solvers for time-varying equations under noise"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "the version and the options built in");
  int exit_code = 0;
  add_run_command(app, exit_code);
  add_batch_command(app, exit_code);
  add_list_command(app, exit_code);
  add_tune_command(app, exit_code);
  add_plot_command(app, exit_code);
  add_reproduce_commands(app, exit_code);
  add_study_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "tvsolve: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return exit_code;
}
