// `tvsolve study order|noise`: the run description's flags (run_flags.hpp) and the study's
// own become a study's options (the experiment, experiments/study/, does the rest), and the
// command line that regenerates the report is written into it.
#include "commands.hpp"
#include "experiment_progress.hpp"
#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/run_description.hpp"

#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

using namespace ::tvsolve::experiments;

template <class Options>
struct Study {
  Options options;
  RunFlags run;  // the description: problem, backend, span, window, injection, noise, seed
  std::vector<std::string> steppers;
  std::string out = "out/study";
  bool plots = true;
  CLI::App* cmd = nullptr;
};

// The flags both studies share; a study's own come after, the plugins' settings last.
template <class Options>
void add_common(CLI::App& cmd, Study<Options>& s) {
  s.cmd = &cmd;
  s.run.add_to(cmd, false, {"stepper", "dt", "x0", "divergence-threshold"});
  cmd.add_option("--stepper", s.steppers, "steppers to compare, repeatable (default: all five)");
  cmd.add_option("--out", s.out, "output folder")->capture_default_str();
  cmd.add_option("--name", s.options.name, "file stem (default study-KIND-PROBLEM)");
  cmd.add_flag("!--no-plots", s.plots, "skip the gnuplot figure");
}

// The study's options from the run description the flags give, and the flags that give them
// again (the report quotes them).
template <class Options>
std::string resolve(const Plugins& plugins, Study<Options>& s) {
  Options& o = s.options;
  Experiment base;
  base.spec.problem = o.problem;
  base.spec.backend = o.backend;
  base.spec.options.t0 = o.t0;
  base.spec.options.tf = o.tf;
  base.spec.noise = o.noise;
  base.spec.seed = o.seed;
  const Experiment e = s.run.resolve_fields(*s.cmd, base);
  o.problem = e.spec.problem;
  o.backend = e.spec.backend;
  o.t0 = e.spec.options.t0;
  o.tf = e.spec.options.tf;
  o.window_set = e.spec.options.window_set;
  o.window = e.spec.options.window;
  o.injection = e.spec.options.injection;
  o.noise = e.spec.noise;
  o.seed = e.spec.seed;
  if (!s.steppers.empty()) o.steppers = s.steppers;
  s.run.settings.check_clashes(*s.cmd, plugins, e.spec);
  assign_study_settings(plugins, o, s.run.settings.collect());
  std::ostringstream flags;
  for (const std::string& f : command_line_of(e)) flags << ' ' << f;
  for (const auto& [key, value] : o.problem_settings.entries())
    flags << " --set=problem." << key << '=' << value;
  for (const auto& [key, value] : o.backend_settings.entries())
    flags << " --set=backend." << key << '=' << value;
  for (const std::string& stepper : o.steppers) flags << " --stepper " << stepper;
  for (const auto& [key, value] : o.gains.entries()) flags << " --set=stepper." << key << '=' << value;
  return flags.str();
}

template <class Options, class Compute>
void run_study(Study<Options>& study, const std::string& kind, const std::string& own,
               Compute compute, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  Options& o = study.options;
  const std::string flags = resolve(plugins, study);
  // Before any work: the report's file stem stays inside --out (the study checks its budget).
  if (!o.name.empty()) report::checked_file_stem(o.name, "--name");
  o.command = "tvsolve study " + kind + flags + own + " --out " + study.out +
              (o.name.empty() ? "" : " --name " + o.name);
  if (study.plots && !report::gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  ExperimentProgress progress("study");
  const StudyResults results = compute(plugins, o, progress.callback());
  progress.finish();
  const report::Report rep = render_study(results, assess_study(results), study.plots);
  std::cout << rep.console;
  report::write_report(rep, study.out, study.plots);
  std::cout << report::written_text(rep, study.out, study.plots) << "\n";
  exit_code = process_exit_code(results.first_failure());
}

}  // namespace

void add_study_commands(CLI::App& app, int& exit_code) {
  CLI::App* study = app.add_subcommand("study", "measure a property of the steppers: order, noise");
  study->require_subcommand(1);

  auto order = std::make_shared<Study<OrderStudyOptions>>();
  CLI::App* cmd =
      study->add_subcommand("order", "fitted convergence order: MSSRE against a ladder of dt");
  add_common(*cmd, *order);
  OrderStudyOptions& d = order->options;
  cmd->add_option("--dt-max", d.dt_max, "the largest dt of the ladder")->capture_default_str();
  cmd->add_option("--ratio", d.ratio, "ratio between neighbouring dt, in (0, 1)")
      ->capture_default_str();
  cmd->add_option("--count", d.count, "number of dt values, at least 5")->capture_default_str();
  order->run.settings.add_to(*cmd, builtin_plugins());
  cmd->callback([order, &exit_code] {
    const OrderStudyOptions& o = order->options;
    std::ostringstream own;
    own << " --dt-max " << o.dt_max << " --ratio " << o.ratio << " --count " << o.count;
    run_study(*order, "order", own.str(), compute_order_study, exit_code);
  });

  auto noise = std::make_shared<Study<NoiseStudyOptions>>();
  cmd = study->add_subcommand("noise",
                              "noise sensitivity: MSSRE against a ladder of noise magnitudes");
  add_common(*cmd, *noise);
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
  noise->run.settings.add_to(*cmd, builtin_plugins());
  cmd->callback([noise, &exit_code] {
    const NoiseStudyOptions& o = noise->options;
    std::ostringstream own;
    own << " --dt " << o.dt << " --noise-template " << o.noise_template << " --magnitude-min "
        << o.magnitude_min << " --ratio " << o.ratio << " --count " << o.count << " --seeds "
        << o.seeds;
    run_study(*noise, "noise", own.str(), compute_noise_study, exit_code);
  });
}

}  // namespace tvsolve::cli
