// tvsolve: solve time-varying equations f(x, t) = 0 under noise, from the command line.
#include "commands.hpp"
#include "signals.hpp"

#include "tvsolve/report/output_file.hpp"

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  using namespace tvsolve::cli;
  CLI::App app{"tvsolve: Newton-type solvers for time-varying equations under noise"};
  app.require_subcommand(1);
  // One line, as every other bad input (set before the subcommands, which copy it).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "tvsolve: error: " + std::string(e.what()) + " (see --help)\n";
  });
  app.set_version_flag("--version", version_text(), "the version and the options built in");
  int exit_code = 0;
  add_run_command(app, exit_code);
  add_batch_command(app, exit_code);
  add_list_command(app, exit_code);
  add_tune_command(app, exit_code);
  add_plot_command(app, exit_code);
  add_reproduce_commands(app, exit_code);
  add_study_commands(app, exit_code);
  handle_signals(false);  // `run` makes its own graceful; any command removes its temporaries
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e) == 0 ? 0 : kExitBadInput;
  } catch (const tvsolve::report::UnusableOutputPath& e) {  // found before the work: bad input
    std::cerr << "tvsolve: error: " << e.what() << "\n";
    exit_code = kExitBadInput;
  } catch (const tvsolve::report::OutputError& e) {
    std::cerr << "tvsolve: error: " << e.what() << "\n";
    exit_code = kExitOutputError;
  } catch (const std::exception& e) {
    std::cerr << "tvsolve: error: " << e.what() << "\n";
    exit_code = kExitBadInput;
  }
  // What was printed must have arrived: a full disk or a closed pipe under stdout is an error.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "tvsolve: error: cannot write to standard output\n";
    return exit_code == 0 ? kExitOutputError : exit_code;
  }
  return exit_code;
}
