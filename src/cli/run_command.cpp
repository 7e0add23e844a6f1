// `tvsolve run [FILE.toml]`: one run, its summary on stdout; optionally its trace as CSV,
// its summary as JSON, its figure, or (--dump) the TOML file of the command instead.
#include "commands.hpp"
#include "run_flags.hpp"
#include "run_outputs.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/run_spec.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

using namespace ::tvsolve::report;

// What the command line says. Each flag given overrides the experiment file's value.
struct RunArgs {
  std::string file;  // a TOML experiment (positional), or none
  RunFlags run;
  RunOutputs outputs;
  std::string dump;
  CLI::App* cmd = nullptr;
};

// The file's experiment (or the defaults), with every flag given on top.
Experiment experiment_of(const RunArgs& a, const Plugins& plugins) {
  Experiment e = a.file.empty() ? Experiment{} : load_experiment(a.file, plugins);
  e.spec = a.run.resolve(plugins, *a.cmd, e.spec);
  RunOutputs& out = e.outputs;
  auto given = [&a](const char* name) { return a.cmd->count(name) > 0; };
  if (given("--trace")) out.trace = a.outputs.trace;
  if (given("--trace-state")) out.trace_state = true;
  if (given("--json")) out.json = a.outputs.json;
  if (given("--plot")) out.plot = a.outputs.plot;
  if (!out.plot.empty()) check_figure_path(out.plot, "--plot");
  return e;
}

void run(RunArgs& a, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  const Experiment e = experiment_of(a, plugins);
  RunParts parts = make_run(plugins, e.spec);  // every check before any work
  if (!e.outputs.trace.empty() && e.outputs.trace_state)
    CsvTraceWriter::check_state_columns(parts.problem->cols());  // a 10^6 state per row is refused
  if (!a.dump.empty()) {  // the file this command corresponds to; it runs with `tvsolve run FILE`
    write_file_atomically(a.dump, experiment_toml(e, plugins));
    std::cout << "wrote " << a.dump << " (not run; run it with `tvsolve run " << a.dump << "`)\n";
    exit_code = 0;
    return;
  }
  const RunOutputs& outputs = e.outputs;
  if (!outputs.plot.empty() && !gnuplot_available())  // before the run, not after it
    throw std::invalid_argument("--plot needs gnuplot (Debian's gnuplot-nox), which cannot be run");
  const bool plot = !outputs.plot.empty();
  std::unique_ptr<CsvTraceWriter> writer;
  std::unique_ptr<PathRecorder> path;
  RunProgress progress;
  std::vector<Observer*> observers{&progress};
  if (!outputs.trace.empty()) {
    writer = std::make_unique<CsvTraceWriter>(outputs.trace, outputs.trace_state);
    observers.push_back(writer.get());
  }
  if (plot) {
    path = PathRecorder::for_problem(*parts.problem);
    if (path) observers.push_back(path.get());
  }
  SimulateOptions options = e.spec.options;
  options.keep_trace = plot;  // the figure draws the trace from memory; the summary needs none
  const Result result =
      simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, options, observers);
  std::cout << result.summary.brief_report() << "\n";
  // (brief_report has the solver's iterations, for iterative backends and the ceres stepper)
  if (!outputs.trace.empty()) std::cout << "  trace written to " << outputs.trace << "\n";
  if (!outputs.json.empty()) {
    write_file_atomically(outputs.json, summary_json(e, result.summary, plugins));
    std::cout << "  summary written to " << outputs.json << "\n";
  }
  if (!outputs.plot.empty()) {
    const Summary& s = result.summary;
    const std::string title = s.problem + ", " + s.stepper + " (" + s.backend + "), noise " +
                              s.disturbance + ", dt " + format_number(s.dt);
    plot_traces(outputs.plot, title, {residual_table(result.trace)}, {s.stepper},
                path ? &path->table() : nullptr, path && path->planar());
    std::cout << "  figure written to " << outputs.plot << "\n";
  }
  exit_code = exit_code_for(result.summary.status);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  args->cmd = cmd;
  cmd->add_option("file", args->file,
                  "a TOML experiment file (docs/toml.md); the flags given override its values")
      ->check(CLI::ExistingFile);
  args->run.add_to(*cmd);
  RunOutputs& outputs = args->outputs;
  cmd->add_option("--trace", outputs.trace,
                  "write the trace as CSV (k,t,residual,iterations per sample)");
  cmd->add_flag("--trace-state", outputs.trace_state, "also write x_k in the trace");
  cmd->add_option("--json", outputs.json, "write the summary and the parameters as JSON");
  cmd->add_option("--plot", outputs.plot,
                  "draw the residual against t (and a tracking problem's path): FILE.png | .svg");
  cmd->add_option("--dump", args->dump,
                  "write the TOML file of this command (flags and file merged) and do not run");
  args->run.settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });
}

}  // namespace tvsolve::cli
