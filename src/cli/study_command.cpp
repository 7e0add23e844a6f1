// `tvsolve study order|noise`: the flags become a study's options (the
// experiment, experiments/study/, does the rest), and the command line that
// regenerates the report is written into it.
#include "commands.hpp"
#include "experiment_progress.hpp"
#include "plugin_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_file.hpp"

#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

using namespace ::tvsolve::experiments;

// The flags both studies share, as given (the report quotes them back).
struct StudyArgs {
  std::vector<std::string> settings;  // problem or backend KEY=VALUE
  double theta = 0.25, eta = 0.25, a1 = 1.0, a2 = 0.25;
  std::string window, injection = "scaled", out = "out/study";
  bool plots = true;
};

template <class Options>
struct Study {
  Options options;
  StudyArgs args;
};

void add_common(CLI::App& cmd, StudyOptions& o, StudyArgs& a) {
  cmd.add_option("--problem", o.problem, "problem name (see `tvsolve list`)")
      ->capture_default_str();
  cmd.add_option("--set", a.settings,
                 "KEY=VALUE for the problem or the backend, repeatable (e.g. m=3)");
  cmd.add_option("--stepper", o.steppers, "steppers to compare, repeatable")->capture_default_str();
  cmd.add_option("--theta", a.theta, "MNI gain")->capture_default_str();
  cmd.add_option("--eta", a.eta, "ZNN / ZDT gain")->capture_default_str();
  cmd.add_option("--a1", a.a1, "NSN proportional gain")->capture_default_str();
  cmd.add_option("--a2", a.a2, "NSN integral gain")->capture_default_str();
  cmd.add_option("--backend", o.backend, "pseudo-inverse backend")->capture_default_str();
  cmd.add_option("--t0", o.t0, "first sample time")->capture_default_str();
  cmd.add_option("--tf", o.tf, "samples while t_k < tf")->capture_default_str();
  cmd.add_option("--window", a.window, "MSSRE window T0,T1 (default: second half of the run)");
  cmd.add_option("--injection", a.injection, "scaled (Delta*omega) | raw (omega)")
      ->capture_default_str();
  cmd.add_option("--noise", o.noise, "a fixed disturbance spec, repeatable and summed");
  cmd.add_option("--seed", o.seed, "seed of the random noise (the first, with --seeds)")
      ->capture_default_str();
  cmd.add_option("--out", a.out, "output folder")->capture_default_str();
  cmd.add_option("--name", o.name, "file stem (default study-KIND-PROBLEM)");
  cmd.add_flag("!--no-plots", a.plots, "skip the gnuplot figure");
}

// The flags that reproduce the options, for the report.
std::string common_flags(const StudyOptions& o, const StudyArgs& a) {
  std::ostringstream s;
  s << "--problem " << o.problem;
  for (const auto& x : a.settings) s << " --set " << x;
  for (const auto& x : o.steppers) s << " --stepper " << x;
  s << " --theta " << a.theta << " --eta " << a.eta << " --a1 " << a.a1 << " --a2 " << a.a2
    << " --backend " << o.backend << " --t0 " << o.t0 << " --tf " << o.tf;
  if (!a.window.empty()) s << " --window " << a.window;
  s << " --injection " << a.injection;
  for (const auto& x : o.noise) s << " --noise " << x;
  s << " --seed " << o.seed;
  return s.str();
}

// Fills what the flags give as text: settings (a problem's or a backend's), gains, window,
// injection.
void resolve(const Plugins& plugins, StudyOptions& o, const StudyArgs& a) {
  Config flat;
  for (const auto& s : a.settings) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--set '" + s + "': expected KEY=VALUE");
    flat.set(s.substr(0, eq), s.substr(eq + 1));
  }
  // A key goes to the problem when its schema declares it, else to the backend's.
  // (and, when neither declares it, to the problem, whose check names the nearest key).
  const Schema& problem = plugins.problems.schema(o.problem);
  const Schema& backend = plugins.backends.schema(o.backend);
  for (const auto& [key, value] : flat.entries())
    (problem.find(key) || !backend.find(key) ? o.problem_settings : o.backend_settings)
        .set(key, value);
  o.gains = Config().set("theta", a.theta).set("eta", a.eta).set("a1", a.a1).set("a2", a.a2);
  o.injection = parse_noise_injection(a.injection);
  o.window_set = !a.window.empty();
  if (o.window_set) o.window = parse_window(a.window);
}

template <class Options, class Compute>
void run_study(Study<Options>& study, const std::string& flags, Compute compute, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  Options& o = study.options;
  const StudyArgs& a = study.args;
  resolve(plugins, o, a);
  // Before any work: the report's file stem stays inside --out (the study checks its budget).
  if (!o.name.empty()) report::checked_file_stem(o.name, "--name");
  o.command = flags + " --out " + a.out + (o.name.empty() ? "" : " --name " + o.name);
  if (a.plots && !report::gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  ExperimentProgress progress("study");
  const StudyResults results = compute(plugins, o, progress.callback());
  progress.finish();
  const report::Report rep = render_study(results, assess_study(results), a.plots);
  std::cout << rep.console;
  report::write_report(rep, a.out, a.plots);
  std::cout << report::written_text(rep, a.out, a.plots) << "\n";
  exit_code = process_exit_code(results.first_failure());
}

}  // namespace

void add_study_commands(CLI::App& app, int& exit_code) {
  CLI::App* study = app.add_subcommand("study", "measure a property of the steppers: order, noise");
  study->require_subcommand(1);

  auto order = std::make_shared<Study<OrderStudyOptions>>();
  CLI::App* cmd =
      study->add_subcommand("order", "fitted convergence order: MSSRE against a ladder of dt");
  add_common(*cmd, order->options, order->args);
  cmd->add_option("--dt-max", order->options.dt_max, "the largest dt of the ladder")
      ->capture_default_str();
  cmd->add_option("--ratio", order->options.ratio, "ratio between neighbouring dt, in (0, 1)")
      ->capture_default_str();
  cmd->add_option("--count", order->options.count, "number of dt values, at least 5")
      ->capture_default_str();
  cmd->callback([order, &exit_code] {
    const OrderStudyOptions& o = order->options;
    std::ostringstream flags;
    flags << "tvsolve study order " << common_flags(o, order->args) << " --dt-max " << o.dt_max
          << " --ratio " << o.ratio << " --count " << o.count;
    run_study(*order, flags.str(), compute_order_study, exit_code);
  });

  auto noise = std::make_shared<Study<NoiseStudyOptions>>();
  cmd = study->add_subcommand("noise",
                              "noise sensitivity: MSSRE against a ladder of noise magnitudes");
  add_common(*cmd, noise->options, noise->args);
  NoiseStudyOptions& n = noise->options;
  cmd->add_option("--dt", n.dt, "sampling period Delta")->capture_default_str();
  cmd->add_option(
         "--noise-template", n.noise_template,
         "disturbance spec with {} for the magnitude: constant:{} | linear:{},0 | uniform:0,{} …")
      ->capture_default_str();
  cmd->add_option("--magnitude-min", n.magnitude_min, "the smallest magnitude")
      ->capture_default_str();
  cmd->add_option("--ratio", n.ratio, "ratio between neighbouring magnitudes, > 1")
      ->capture_default_str();
  cmd->add_option("--count", n.count, "number of magnitudes")->capture_default_str();
  cmd->add_option("--seeds", n.seeds, "random noise: seeds per magnitude (the worst is fitted)")
      ->capture_default_str();
  cmd->callback([noise, &exit_code] {
    const NoiseStudyOptions& o = noise->options;
    std::ostringstream flags;
    flags << "tvsolve study noise " << common_flags(o, noise->args) << " --dt " << o.dt
          << " --noise-template " << o.noise_template << " --magnitude-min " << o.magnitude_min
          << " --ratio " << o.ratio << " --count " << o.count << " --seeds " << o.seeds;
    run_study(*noise, flags.str(), compute_noise_study, exit_code);
  });
}

}  // namespace tvsolve::cli
