// `tvsolve tune`: the gains that minimize an objective of a run (docs/tuning.md),
// with the flags of `run` for the run itself.
#include "commands.hpp"
#include "experiment_progress.hpp"
#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/experiments/tune.hpp"
#include "tvsolve/experiments/tune_report.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/run_figure.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

using namespace ::tvsolve::report;

struct TuneArgs {
  RunFlags run;
  CLI::App* cmd = nullptr;
  std::string objective = "mssre", algorithm = "auto", robust_seeds, json, plot, history;
  std::vector<std::string> gains, ranges, robust_noise;
  TuneOptions options;
};

// "KEY=LO,HI" → the range of one gain.
void parse_range(const std::string& text, std::map<std::string, GainRange>& ranges) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--range '" + text + "': expected KEY=LO,HI");
  const std::vector<double> v = parse_doubles(text.substr(eq + 1), "--range " + text);
  if (v.size() != 2) throw std::invalid_argument("--range '" + text + "': expected KEY=LO,HI");
  if (!ranges.emplace(text.substr(0, eq), GainRange{v[0], v[1]}).second)
    throw std::invalid_argument("--range: '" + text.substr(0, eq) + "' is given twice");
}

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream fields(text);
  for (std::string field; std::getline(fields, field, ',');) {
    const long seed = parse_integer(field, "--robust-seeds");
    if (seed < 0) throw std::invalid_argument("--robust-seeds: seed " + field + " is negative");
    seeds.push_back(static_cast<std::uint64_t>(seed));
  }
  if (seeds.empty() || text.back() == ',')
    throw std::invalid_argument("--robust-seeds '" + text + "': expected S1,S2,...");
  return seeds;
}

void tune(TuneArgs& a, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  TuneOptions& o = a.options;
  o.base = a.run.resolve_spec(plugins, *a.cmd);
  o.gains = a.gains;
  for (const std::string& r : a.ranges) parse_range(r, o.ranges);
  o.objective = parse_tune_objective(a.objective);
  o.algorithm = parse_tune_algorithm(a.algorithm);
  o.robust_noise = a.robust_noise;
  if (!a.robust_seeds.empty()) o.robust_seeds = parse_seeds(a.robust_seeds);
  // Every file tune writes, checked together before the search.
  if (!a.plot.empty()) check_figure_path(a.plot, "--plot");
  OutputPlan()
      .output("--json file", a.json)
      .output("--plot file", a.plot)
      .output("--history file", a.history)
      .check();
  if (!a.plot.empty() && !gnuplot_available())
    throw std::invalid_argument("--plot needs gnuplot (Debian: gnuplot-nox), which cannot be run");

  ExperimentProgress progress("tune", "evaluations");
  o.progress = progress.callback();
  const TuneResult result = tvsolve::tune(plugins, o);  // bad input throws before any run
  progress.finish();
  std::cout << tune_report_text(result);
  if (!a.json.empty()) {
    write_file_atomically(a.json, tune_json(result));
    std::cout << "  json written to " << a.json << "\n";
  }
  if (!a.history.empty()) write_file_atomically(a.history, tune_history_csv(result));
  if (!a.plot.empty()) {
    draw_tune_history(result, a.plot);
    std::cout << "  plot written to " << a.plot << "\n";
  }
  exit_code = 0;
  if (result.every_point_failed) {
    const TuneEvaluation& best = result.best();
    std::cerr << "tvsolve: tune: every one of the " << result.evaluations
              << " points evaluated failed (" << best.failure << "); kept the best found, "
              << tune_gains_text(result, result.gains) << "\n";
    exit_code = best.refused ? kExitBadInput : process_exit_code(best.status);
  }
}

}  // namespace

void add_tune_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TuneArgs>();
  TuneOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand(
      "tune", "find the gains that minimize an objective of a run, inside the stability region");
  args->cmd = cmd;
  args->run.add_to(*cmd);
  cmd->add_option("--objective", args->objective,
                  "mssre (over --window) | settling (time to stay within --settle-tolerance)")
      ->capture_default_str()->group("Tuning");
  cmd->add_option("--settle-tolerance", o.settling_tolerance, "tolerance of the settling time")
      ->capture_default_str()->group("Tuning");
  cmd->add_option("--effort-weight", o.effort_weight,
                  "adds W * sum ||x_{k+1} - x_k|| (the control effort) to the objective")
      ->capture_default_str()->group("Tuning");
  cmd->add_option("--gain", args->gains,
                  "a gain to tune, repeatable (default: theta for mni, a1 and a2 for nsn, eta for "
                  "znn and zdt)")->group("Tuning");
  cmd->add_option("--range", args->ranges,
                  "KEY=LO,HI: search LO <= KEY <= HI, inside the stability region (default: all "
                  "of it)")->group("Tuning");
  cmd->add_option("--algorithm", args->algorithm,
                  "auto (cobyla for mssre or a constrained region, else bobyqa) | bobyqa | "
                  "cobyla | direct | crs2")
      ->capture_default_str()->group("Tuning");
  cmd->add_option("--max-evaluations", o.max_evaluations, "calls of the objective by NLopt")
      ->capture_default_str()->group("Tuning");
  cmd->add_option("--xtol", o.xtol_rel,
                  "stop when a step moves every gain by less than this, relatively")
      ->capture_default_str()->group("Tuning");
  cmd->add_option("--robust-noise", args->robust_noise,
                  "robust tuning: a disturbance spec added to --noise, repeatable; the objective "
                  "is the worst case over them (and --robust-seeds)")->group("Tuning");
  cmd->add_option("--robust-seeds", args->robust_seeds,
                  "robust tuning: S1,S2,... the seeds every scenario runs with")->group("Tuning");
  cmd->add_option("--json", args->json,
                  "write gains, objective_start, objective, evaluations, history ... as JSON")
      ->group("Output");
  cmd->add_option("--plot", args->plot, "draw the objective along the search into a PNG")
      ->group("Output");
  cmd->add_option("--history", args->history, "write every evaluated point as CSV")
      ->group("Output");
  args->run.settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] { tune(*args, exit_code); });
}

}  // namespace tvsolve::cli
