// `tvsolve run`: one run, its summary on stdout, optionally its trace as CSV.
#include "commands.hpp"
#include "plugin_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/progress.hpp"
#include "tvsolve/run_spec.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {

int exit_code_for(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return 0;
    case RunStatus::Diverged: return 3;
    case RunStatus::NonFinite: return 4;
    case RunStatus::Singular: return 5;
    case RunStatus::EvaluationFailed: return 6;
    case RunStatus::NotConverged: return 7;
    case RunStatus::Interrupted: return 130;
  }
  return 1;
}

namespace {

struct RunArgs {
  RunSpec spec;
  std::string x0, window, trace, injection = "scaled";
  bool trace_state = false;
  PluginFlags settings;
};

void run(RunArgs& a, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  RunSpec& spec = a.spec;
  spec.options.injection = parse_noise_injection(a.injection);
  if (!a.window.empty()) spec.options.window = parse_window(a.window);
  spec.options.window_set = !a.window.empty();
  if (!a.x0.empty()) spec.x0 = parse_doubles(a.x0, "--x0");
  assign_settings(plugins, spec, a.settings.collect());

  RunParts parts = make_run(plugins, spec);  // every check before any work
  if (!a.trace.empty() && a.trace_state) CsvTraceWriter::check_state_columns(parts.problem->cols());
  std::unique_ptr<CsvTraceWriter> writer;
  ProgressLine progress(std::cerr, ProgressLine::stderr_is_terminal());
  std::vector<Observer*> observers{&progress};
  if (!a.trace.empty()) {
    writer = std::make_unique<CsvTraceWriter>(a.trace, a.trace_state);
    observers.push_back(writer.get());
  }
  spec.options.keep_trace = false;  // the summary needs no trace in memory
  const Result result = simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0,
                                 spec.options, observers);
  std::cout << result.summary.brief_report() << "\n";
  if (writer) std::cout << "  trace written to " << a.trace << "\n";
  exit_code = exit_code_for(result.summary.status);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  RunSpec& spec = args->spec;
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  cmd->add_option("--problem", spec.problem, "problem name (see `tvsolve list`)")->capture_default_str();
  cmd->add_option("--stepper", spec.stepper, "stepper name (see `tvsolve list`)")->capture_default_str();
  cmd->add_option("--backend", spec.backend, "pseudo-inverse backend (see `tvsolve list`)")
      ->capture_default_str();
  cmd->add_option("--dt", spec.options.dt, "sampling period Delta (s)")->capture_default_str();
  cmd->add_option("--t0", spec.options.t0, "first sample time")->capture_default_str();
  cmd->add_option("--tf", spec.options.tf, "samples k = 0, 1, ... while t_k < tf")->capture_default_str();
  cmd->add_option("--x0", args->x0, "initial state, comma-separated (default: the problem's)");
  cmd->add_option("--noise", spec.noise,
                  "disturbance spec, repeatable and summed, e.g. constant:200 (see `tvsolve list`)");
  cmd->add_option("--injection", args->injection,
                  "how noise enters the update: scaled (Delta*omega, default) | raw (omega)")
      ->capture_default_str();
  cmd->add_option("--seed", spec.seed, "seed of the random noise")->capture_default_str();
  cmd->add_option("--window", args->window, "MSSRE window T0,T1 (default: second half of the run)");
  cmd->add_option("--trace", args->trace,
                  "write the trace as CSV (k,t,residual,iterations per sample)");
  cmd->add_flag("--trace-state", args->trace_state, "also write x_k in the trace");
  args->settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });
}

}  // namespace tvsolve::cli
