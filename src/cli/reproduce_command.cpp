// `tvsolve reproduce NAME`: one subcommand for each entry of the registry of reproductions
// (experiments/reproductions.hpp), its flags from the entry's settings; the experiment computes,
// assesses and renders, the report layer writes. Nothing here knows what an experiment measures.
#include "commands.hpp"

#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/experiments/reproductions.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_plan.hpp"

#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

struct ReproduceArgs {
  std::map<std::string, std::string> settings;  // the flags given: KEY → VALUE
  std::string out;
  bool plots = true;
  CLI::App* cmd = nullptr;
};

void reproduce(const experiments::Reproduction& r, const ReproduceArgs& a, int& exit_code) {
  Config settings;
  for (const auto& [key, value] : a.settings)
    if (a.cmd->count("--" + key) > 0) settings.set(key, value);
  report::OutputPlan().folder("--out folder", a.out).check();  // before any work
  if (a.plots && !report::gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  report::ProgressBar progress(r.name, 0, "runs");
  const experiments::ReproductionOutcome outcome =
      experiments::reproduce(plugin_set(), r.name, settings, progress.tracker());
  progress.finish();
  std::cout << outcome.report.console;
  report::write_report(outcome.report, a.out, a.plots);
  std::cout << report::written_text(outcome.report, a.out, a.plots) << "\n";
  exit_code = process_exit_code(outcome.status);
}

}  // namespace

void add_reproduce_commands(CLI::App& app, int& exit_code) {
  CLI::App* parent = app.add_subcommand("reproduce", "reproduce an experiment of the seed papers");
  parent->require_subcommand(1);
  for (const experiments::Reproduction& r : experiments::reproductions()) {
    auto a = std::make_shared<ReproduceArgs>();
    a->out = r.out;
    a->cmd = parent->add_subcommand(r.name, r.description);
    a->cmd->add_option("--out", a->out, "output folder")->capture_default_str();
    for (const Setting& s : r.settings.settings())
      a->cmd->add_option("--" + s.key, a->settings[s.key], s.help)->default_str(s.default_text);
    a->cmd->add_flag("!--no-plots", a->plots, "skip the gnuplot figures");
    a->cmd->callback([&r, a, &exit_code] { reproduce(r, *a, exit_code); });
  }
}

}  // namespace tvsolve::cli
