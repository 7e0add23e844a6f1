// `tvsolve run [FILE.toml]`: one run, its summary on stdout; optionally its trace as CSV,
// its summary as JSON, its figure, or (--dump) the TOML file of the command instead.
#include "commands.hpp"
#include "plugin_flags.hpp"
#include "run_outputs.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/run_spec.hpp"

#include <cstdio>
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

// What the command line says. Each flag given overrides the experiment file's value.
struct RunArgs {
  std::string file;  // a TOML experiment (positional), or none
  Experiment flags;
  std::string x0, window, injection = "scaled", dump;
  PluginFlags settings;
  CLI::App* cmd = nullptr;
};

// Files a run writes for itself (the figure's data), removed however the run ends.
struct ScratchFiles {
  std::vector<std::string> paths;
  ~ScratchFiles() {
    for (const std::string& p : paths) std::remove(p.c_str());
  }
};

// The file's experiment (or the defaults), with every flag given on top.
Experiment experiment_of(const RunArgs& a, const Plugins& plugins) {
  Experiment e = a.file.empty() ? Experiment{} : load_experiment(a.file, plugins);
  RunSpec& spec = e.spec;
  const RunSpec& flag = a.flags.spec;
  auto given = [&a](const char* name) { return a.cmd->count(name) > 0; };
  if (given("--problem")) spec.problem = flag.problem;
  if (given("--stepper")) spec.stepper = flag.stepper;
  if (given("--backend")) spec.backend = flag.backend;
  if (given("--dt")) spec.options.dt = flag.options.dt;
  if (given("--t0")) spec.options.t0 = flag.options.t0;
  if (given("--tf")) spec.options.tf = flag.options.tf;
  if (given("--noise")) spec.noise = flag.noise;
  if (given("--seed")) spec.seed = flag.seed;
  if (given("--injection")) spec.options.injection = parse_noise_injection(a.injection);
  if (given("--x0")) spec.x0 = parse_doubles(a.x0, "--x0");
  if (given("--window")) {
    spec.options.window = parse_window(a.window);
    spec.options.window_set = true;
  }
  RunOutputs& out = e.outputs;
  if (given("--trace")) out.trace = a.flags.outputs.trace;
  if (given("--trace-state")) out.trace_state = true;
  if (given("--json")) out.json = a.flags.outputs.json;
  if (given("--plot")) out.plot = a.flags.outputs.plot;
  assign_settings(plugins, spec, a.settings.collect());
  if (!out.plot.empty()) check_figure_path(out.plot, "--plot");
  return e;
}

void run(RunArgs& a, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  const Experiment e = experiment_of(a, plugins);
  RunParts parts = make_run(plugins, e.spec);  // every check before any work
  if (!a.dump.empty()) {  // the file this command corresponds to; it runs with `tvsolve run FILE`
    write_file_atomically(a.dump, experiment_toml(e, plugins));
    std::cout << "wrote " << a.dump << " (not run; run it with `tvsolve run " << a.dump << "`)\n";
    exit_code = 0;
    return;
  }
  const RunOutputs& outputs = e.outputs;
  if (!outputs.plot.empty() && !gnuplot_available())  // before the run, not after it
    throw std::invalid_argument("--plot needs gnuplot (Debian's gnuplot-nox), which cannot be run");
  // --plot draws from a trace file: the one asked for, or one of its own, removed afterwards.
  const std::string trace = !outputs.trace.empty() ? outputs.trace
                            : !outputs.plot.empty() ? outputs.plot + ".trace.csv" : "";
  const std::string path_csv = outputs.plot + ".path.csv";
  ScratchFiles scratch;
  if (trace != outputs.trace) scratch.paths.push_back(trace);
  std::unique_ptr<CsvTraceWriter> writer;
  std::unique_ptr<PathRecorder> path;
  RunProgress progress;
  std::vector<Observer*> observers{&progress};
  if (!trace.empty()) {
    writer = std::make_unique<CsvTraceWriter>(trace, outputs.trace_state);
    observers.push_back(writer.get());
  }
  if (!outputs.plot.empty()) {
    path = PathRecorder::for_problem(*parts.problem, path_csv);
    if (path) {
      observers.push_back(path.get());
      scratch.paths.push_back(path_csv);
    }
  }
  SimulateOptions options = e.spec.options;
  options.keep_trace = false;  // the summary needs no trace in memory
  const Result result =
      simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, options, observers);
  std::cout << result.summary.brief_report() << "\n";
  if (!outputs.trace.empty()) std::cout << "  trace written to " << outputs.trace << "\n";
  if (!outputs.json.empty()) {
    write_file_atomically(outputs.json, summary_json(e, result.summary, plugins));
    std::cout << "  summary written to " << outputs.json << "\n";
  }
  if (!outputs.plot.empty()) {
    const Summary& s = result.summary;
    const std::string title = s.problem + ", " + s.stepper + " (" + s.backend + "), noise " +
                              s.disturbance + ", dt " + format_number(s.dt);
    plot_traces(outputs.plot, title, {trace}, {s.stepper}, path ? path_csv : "",
                path && path->planar());
    std::cout << "  figure written to " << outputs.plot << "\n";
  }
  exit_code = exit_code_for(result.summary.status);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  RunSpec& spec = args->flags.spec;
  RunOutputs& outputs = args->flags.outputs;
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  args->cmd = cmd;
  cmd->add_option("file", args->file,
                  "a TOML experiment file (docs/toml.md); the flags given override its values")
      ->check(CLI::ExistingFile);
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
  cmd->add_option("--trace", outputs.trace, "write the trace as CSV (k,t,residual per sample)");
  cmd->add_flag("--trace-state", outputs.trace_state, "also write x_k in the trace");
  cmd->add_option("--json", outputs.json, "write the summary and the parameters as JSON");
  cmd->add_option("--plot", outputs.plot,
                  "draw the residual against t (and a tracking problem's path): FILE.png | .svg");
  cmd->add_option("--dump", args->dump,
                  "write the TOML file of this command (flags and file merged) and do not run");
  args->settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });
}

}  // namespace tvsolve::cli
