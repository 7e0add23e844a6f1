// The subcommands of the `tvsolve` tool. Each adds itself to the app and
// sets `exit_code` when it runs.
#pragma once

#include "tvsolve/simulate.hpp"

#include <CLI/CLI.hpp>

namespace tvsolve::cli {

// Exit codes: 0 completed, 1 an output could not be written (a full disk, a
// closed stdout), 2 bad input, 3 diverged, 4 non-finite, 5 singular,
// 6 evaluation failed, 7 not converged, 130 interrupted (SIGINT or SIGTERM).
constexpr int kExitOutputError = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

// `tvsolve --version`: the version, the library kind and the optional parts compiled in.
std::string version_text();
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
