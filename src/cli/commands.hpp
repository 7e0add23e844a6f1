// The subcommands of the `tvsolve` tool. Each adds itself to the app and
// sets `exit_code` when it runs.
#pragma once

#include "tvsolve/report/files.hpp"
#include "tvsolve/simulate.hpp"

#include <CLI/CLI.hpp>

namespace tvsolve::cli {

using namespace ::tvsolve::report;

// Exit codes: 0 completed, 2 bad input, 3 diverged, 4 non-finite, 5 singular.
constexpr int kExitBadInput = 2;
int exit_code_for(RunStatus status);

void add_run_command(CLI::App& app, int& exit_code);
void add_batch_command(CLI::App& app, int& exit_code);
void add_list_command(CLI::App& app, int& exit_code);
void add_table1_command(CLI::App& reproduce, int& exit_code);
// The tracking reproductions: their runs that fail are results, not errors.
void add_puma560_command(CLI::App& reproduce);
void add_panda_clover_command(CLI::App& reproduce);
void add_serial_butterfly_command(CLI::App& reproduce);
void add_stewart_command(CLI::App& reproduce);
void add_study_order_command(CLI::App& study, int& exit_code);
void add_study_noise_command(CLI::App& study, int& exit_code);

}  // namespace tvsolve::cli
