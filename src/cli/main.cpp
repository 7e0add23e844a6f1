// tvsolve: solve time-varying equations f(x, t) = 0 under noise, from the command line.
#include "commands.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/plugin_loader.hpp"
#include "tvsolve/printable.hpp"
#include "tvsolve/report/cli_help.hpp"
#include "tvsolve/report/interrupts.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/run_checks.hpp"
#include "tvsolve/version.hpp"

#include <cstdio>
#include <iostream>
#include <new>
#include <sstream>

tvsolve::Plugins& tvsolve::cli::plugin_set() {
  static Plugins set;  // filled first thing in main
  return set;
}

int main(int argc, char** argv) {
  using namespace tvsolve::cli;
  CLI::App app{"tvsolve: Newton-type solvers for time-varying equations under noise"};
  std::vector<std::string> plugin_files;  // loaded before the parse (below): here for --help
  const std::string plugin_help = "load the plugin file PATH (repeatable; before or after the command)";
  app.add_option("--plugin", plugin_files, plugin_help)->type_name("PATH")->allow_extra_args(false);
  app.require_subcommand(1);
  app.formatter(std::make_shared<tvsolve::report::HelpFormatter>());  // the commands copy it
  // One line, as every other bad input (set before the subcommands, which copy it); every
  // error line goes through error_line, which escapes control bytes and caps the length.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return tvsolve::error_line(std::string(e.what()) + " (see --help)");
  });
  app.set_version_flag("--version", tvsolve::version_text(),
                       "the version, the code generation and the options built in");
  int exit_code = 0;
  // `run` and `batch` make their own graceful; any command removes its temporaries.
  tvsolve::report::handle_signals(false);
  // Under mpirun with one command line every rank refuses it alike: rank 0 alone prints (an
  // error naming its rank, RanksError, is printed by the rank it names).
  std::ostringstream discarded;
  std::ostream& err = tvsolve::error_printed_by_rank_zero() ? discarded : std::cerr;
  try {
    // The plugins first: the commands' flags are made from their settings.
    plugin_set() = tvsolve::program_plugins(tvsolve::plugin_arguments(argc, argv));
    add_run_command(app, exit_code);
    add_batch_command(app, exit_code);
    add_list_command(app, exit_code);
    add_tune_command(app, exit_code);
    add_plot_command(app, exit_code);
    add_reproduce_commands(app, exit_code);
    add_study_commands(app, exit_code);
    // Every command takes --plugin too (run's family declares its own, a run field): the files
    // were loaded above from wherever they stand on the line.
    std::vector<CLI::App*> commands = app.get_subcommands([](CLI::App*) { return true; });
    for (std::size_t i = 0; i < commands.size(); ++i) {
      CLI::App* cmd = commands[i];
      for (CLI::App* sub : cmd->get_subcommands([](CLI::App*) { return true; })) commands.push_back(sub);
      if (!cmd->get_option_no_throw("--plugin"))
        cmd->add_option("--plugin", plugin_files, plugin_help)->type_name("PATH")->allow_extra_args(false);
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e, &err == &std::cerr ? std::cout : discarded, err) == 0 ? 0
                                                                                 : kExitBadInput;
  } catch (const tvsolve::report::UnusableOutputPath& e) {  // found before the work: bad input
    err << tvsolve::error_line(e.what());
    exit_code = kExitBadInput;
  } catch (const tvsolve::report::OutputError& e) {
    err << tvsolve::error_line(e.what());
    exit_code = kExitOutputError;
  } catch (const std::bad_alloc& e) {  // an OutOfMemory names what ran out
    err << tvsolve::error_line(dynamic_cast<const tvsolve::OutOfMemory*>(&e)
                                   ? std::string(e.what())
                                   : "out of memory (" + std::string(e.what()) + ")");
    exit_code = tvsolve::process_exit_code(tvsolve::RunStatus::OutOfMemory);
  } catch (const std::exception& e) {
    (dynamic_cast<const tvsolve::RanksError*>(&e) ? std::cerr : err) << tvsolve::error_line(e.what());
    exit_code = kExitBadInput;
  }
  // What was printed must have arrived: a full disk or a closed pipe under stdout is an error.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << tvsolve::error_line("cannot write to standard output");
    return exit_code == 0 ? kExitOutputError : exit_code;
  }
  return exit_code;
}
