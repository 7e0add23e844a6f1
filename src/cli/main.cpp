// tvsolve: solve time-varying equations f(x, t) = 0 under noise, from the command line.
#include "commands.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace tvsolve::cli;
  CLI::App app{"tvsolve: Newton-type solvers for time-varying equations under noise"};
  app.require_subcommand(1);
  int exit_code = 0;
  add_run_command(app, exit_code);
  add_batch_command(app, exit_code);
  add_list_command(app, exit_code);
  CLI::App* reproduce = app.add_subcommand("reproduce", "reproduce an experiment of the seed papers");
  reproduce->require_subcommand(1);
  add_table1_command(*reproduce, exit_code);
  add_puma560_command(*reproduce);
  add_panda_clover_command(*reproduce);
  add_serial_butterfly_command(*reproduce);
  add_stewart_command(*reproduce);
  CLI::App* study = app.add_subcommand("study", "measure a property of the steppers: order, noise");
  study->require_subcommand(1);
  add_study_order_command(*study, exit_code);
  add_study_noise_command(*study, exit_code);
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
