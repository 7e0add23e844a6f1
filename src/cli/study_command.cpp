// `tvsolve study order|noise`: the run description's flags (run_flags.hpp) fill the study's run,
// the study's own settings (its ladder, declared in experiments/study.hpp) make its flags, and
// the experiment (experiments/study/) does the rest; the command line that regenerates the
// report is written into it.
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/report/output_plan.hpp"

#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

using namespace ::tvsolve::experiments;

template <class Options>
struct Study {
  std::string kind;
  const OptionsSchema<Options>* settings = nullptr;  // the study's own: its ladder
  std::map<std::string, std::string> own;            // their flags given: KEY → VALUE
  RunFlags run;  // the description: problem, backend, span, window, injection, noise, seed
  std::vector<std::string> steppers;
  std::string out = "out/study", name;
  bool plots = true;
  CLI::App* cmd = nullptr;
};

// The study's options from its flags, with the command line that gives them again (the report
// quotes it).
template <class Options>
Options resolve(const Plugins& plugins, const Study<Options>& s) {
  Config own;
  for (const auto& [key, value] : s.own)
    if (s.cmd->count("--" + key) > 0) own.set(key, value);
  s.settings->schema().check(own, "study " + s.kind);
  Options o = s.settings->read(Settings(s.settings->schema(), own));
  Experiment e;
  e.spec = o.run;
  e = s.run.resolve_fields(*s.cmd, std::move(e));
  o.run = e.spec;
  o.run.plugins = plugins.files;
  if (!s.steppers.empty()) o.steppers = s.steppers;
  o.name = s.name;
  s.run.settings.check_clashes(*s.cmd, plugins, o.run);
  assign_study_settings(plugins, o, s.run.settings.collect());
  o.command = study_command_line(plugins, o, s.out);
  return o;
}

template <class Options, class Compute>
void run_study(const Study<Options>& study, Compute compute, int& exit_code) {
  const Plugins& plugins = plugin_set();
  const Options o = resolve(plugins, study);
  // Before any work: the report's file stem stays inside --out, and the folder can be made
  // (the study checks its budget).
  if (!o.name.empty()) report::checked_file_stem(o.name, "--name");
  report::OutputPlan().folder("--out folder", study.out).check();
  if (study.plots && !report::gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  report::ProgressBar progress("study", 0, "runs");
  const StudyResults results = compute(plugins, o, progress.tracker());
  progress.finish();
  const report::Report rep = render_study(results, assess_study(results), study.plots);
  std::cout << rep.console;
  report::write_report(rep, study.out, study.plots);
  std::cout << report::written_text(rep, study.out, study.plots) << "\n";
  exit_code = process_exit_code(results.first_failure());
}

template <class Options, class Compute>
void add_study(CLI::App& parent, const std::string& kind, const std::string& help,
               const OptionsSchema<Options>& settings, Compute compute, int& exit_code) {
  auto s = std::make_shared<Study<Options>>();
  s->kind = kind;
  s->settings = &settings;
  s->cmd = parent.add_subcommand(kind, help);
  CLI::App& cmd = *s->cmd;
  s->run.add_to(cmd, false, study_unread_fields());
  cmd.add_option("--stepper", s->steppers, "steppers to compare, repeatable (default: all five)");
  cmd.add_option("--out", s->out, "output folder")->capture_default_str();
  cmd.add_option("--name", s->name, "file stem (default study-KIND-PROBLEM)");
  cmd.add_flag("!--no-plots", s->plots, "skip the gnuplot figure");
  for (const Setting& setting : settings.schema().settings())
    cmd.add_option("--" + setting.key, s->own[setting.key], setting.help)
        ->default_str(setting.default_text);
  s->run.settings.add_to(cmd, plugin_set());  // the plugins' settings last
  cmd.callback([s, compute, &exit_code] { run_study(*s, compute, exit_code); });
}

}  // namespace

void add_study_commands(CLI::App& app, int& exit_code) {
  CLI::App* study = app.add_subcommand("study", "measure a property of the steppers: order, noise");
  study->require_subcommand(1);
  add_study(*study, "order", "fitted convergence order: MSSRE against a ladder of dt",
            order_study_settings(), compute_order_study, exit_code);
  add_study(*study, "noise", "noise sensitivity: MSSRE against a ladder of noise magnitudes",
            noise_study_settings(), compute_noise_study, exit_code);
}

}  // namespace tvsolve::cli
