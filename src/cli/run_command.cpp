// `tvsolve run`: one run, its summary on stdout, optionally its trace as CSV.
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/csv_trace.hpp"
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

struct RunArgs : RunFlags {
  std::string trace;
  bool trace_state = false;
};

void run(RunArgs& a, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  RunSpec& spec = a.spec;
  read_run_flags(a);
  assign_settings(plugins, spec, a.settings.collect());

  RunParts parts = make_run(plugins, spec);  // every check before any work
  std::unique_ptr<CsvTraceWriter> writer;
  std::vector<Observer*> observers;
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
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  add_run_flags(*cmd, *args);
  cmd->add_option("--trace", args->trace, "write the trace as CSV (k,t,residual per sample)");
  cmd->add_flag("--trace-state", args->trace_state, "also write x_k in the trace");
  args->settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });
}

}  // namespace tvsolve::cli
