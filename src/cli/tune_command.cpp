// `tvsolve tune`: the gains that minimize an objective of a run (docs/tuning.md),
// with the flags of `run` for the run itself.
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/experiments/tune.hpp"
#include "tvsolve/experiments/tune_report.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/printable.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/run_figure.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

using namespace ::tvsolve::report;

struct TuneArgs {
  RunFlags run;
  CLI::App* cmd = nullptr;
  std::map<std::string, std::string> tuning;  // the flags of tune_settings(): KEY → VALUE
  std::string robust_seeds, json, plot, history;
  std::vector<std::string> gains, ranges, robust_noise;
};

void tune(TuneArgs& a, int& exit_code) {
  const Plugins& plugins = plugin_set();
  Config tuning;
  for (const auto& [key, value] : a.tuning)
    if (a.cmd->count("--" + key) > 0) tuning.set(key, value);
  tune_settings().schema().check(tuning, "tune");
  TuneOptions o = tune_settings().read(Settings(tune_settings().schema(), tuning));
  o.base = a.run.resolve_spec(plugins, *a.cmd);
  o.gains = a.gains;
  for (const std::string& r : a.ranges) parse_gain_range(r, o.ranges, "--range");
  o.robust_noise = a.robust_noise;
  if (!a.robust_seeds.empty()) o.robust_seeds = parse_seed_list(a.robust_seeds, "--robust-seeds");
  // Every file tune writes, checked together before the search.
  if (!a.plot.empty()) check_figure_path(a.plot, "--plot");
  OutputPlan()
      .output("--json file", a.json)
      .output("--plot file", a.plot)
      .output("--history file", a.history)
      .check();
  if (!a.plot.empty() && !gnuplot_available())
    throw std::invalid_argument("--plot needs gnuplot (Debian: gnuplot-nox), which cannot be run");

  ProgressBar progress("tune", 0, "evaluations");
  o.progress = progress.tracker();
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
    std::cerr << "tvsolve: tune: "
              << message_line("every one of the " + std::to_string(result.evaluations) +
                              " points evaluated failed (" + best.failure +
                              "); kept the best found, " + tune_gains_text(result, result.gains))
              << "\n";
    exit_code = best.refused ? kExitBadInput : process_exit_code(best.status);
  }
}

}  // namespace

void add_tune_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "find the gains that minimize an objective of a run, inside the stability region");
  args->cmd = cmd;
  args->run.add_to(*cmd);
  for (const Setting& s : tune_settings().schema().settings())
    cmd->add_option("--" + s.key, args->tuning[s.key], s.help)
        ->default_str(s.default_text)->group("Tuning");
  cmd->add_option("--gain", args->gains,
                  "a gain to tune, repeatable (default: " +
                      default_tuned_gains_text(plugin_set()) + ")")->group("Tuning");
  cmd->add_option("--range", args->ranges,
                  "KEY=LO,HI: search LO <= KEY <= HI, inside the stability region (default: all "
                  "of it)")->group("Tuning");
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
  args->run.settings.add_to(*cmd, plugin_set());
  cmd->callback([args, &exit_code] { tune(*args, exit_code); });
}

}  // namespace tvsolve::cli
