// The subcommands of the `tvsolve` tool. Each adds itself to the app and
// sets `exit_code` when it runs.
#pragma once

#include "tvsolve/exit_codes.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/simulate.hpp"

#include <CLI/CLI.hpp>

namespace tvsolve::cli {

// The exit codes: tvsolve::exit_codes() (exit_codes.hpp), shown by --help.
using tvsolve::kExitBadInput, tvsolve::kExitOutputError;

// This process's plugin set: built in, TVSOLVE_PLUGIN_PATH's, --plugin's, experiment files'.
Plugins& plugin_set();
void add_run_command(CLI::App& app, int& exit_code);
void add_batch_command(CLI::App& app, int& exit_code);
void add_list_command(CLI::App& app, int& exit_code);
void add_tune_command(CLI::App& app, int& exit_code);
// `tvsolve plot A.csv B.csv … --out FILE.png`: traces of earlier runs, overlaid.
void add_plot_command(CLI::App& app, int& exit_code);
// `reproduce NAME`, one subcommand per entry of experiments::reproductions(); runs of a
// reproduction that fail are results, not errors.
void add_reproduce_commands(CLI::App& app, int& exit_code);
// `study order|noise`.
void add_study_commands(CLI::App& app, int& exit_code);

}  // namespace tvsolve::cli
