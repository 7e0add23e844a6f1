#include "run_outputs.hpp"

#include "commands.hpp"

#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/run_figure.hpp"
#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"
#endif

#include <iostream>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

#ifndef TVSOLVE_HAVE_TOML
[[noreturn]] void no_toml() {
  throw std::invalid_argument(
      "this tvsolve was built without TOML support (install libtomlplusplus-dev and rebuild)");
}
#endif

}  // namespace

Experiment load_experiment(const std::string& path, const Plugins& plugins) {
#ifdef TVSOLVE_HAVE_TOML
  return read_experiment_file(path, plugins);
#else
  (void)path, (void)plugins;
  no_toml();
#endif
}

std::string experiment_toml(const Experiment& experiment, const Plugins& plugins) {
#ifdef TVSOLVE_HAVE_TOML
  return experiment_to_toml(experiment, plugins);
#else
  (void)experiment, (void)plugins;
  no_toml();
#endif
}

void add_plot_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::vector<std::string> traces, labels;
    std::string out, title = "tvsolve";
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "draw the residual of traces written by `run --trace`, overlaid, on a log axis");
  cmd->add_option("traces", a->traces, "CSV traces (header k,t,residual,...)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "the figure, FILE.png or FILE.svg")->required();
  cmd->add_option("--label", a->labels,
                  "legend text of each trace, in order (default: file names)");
  cmd->add_option("--title", a->title, "title of the figure")->capture_default_str();
  cmd->callback([a, &exit_code] {
    report::check_figure_path(a->out, "--out");
    report::OutputPlan plan;
    for (const std::string& trace : a->traces) plan.input("trace '" + trace + "'", trace);
    plan.output("--out file", a->out).check();
    if (!a->labels.empty() && a->labels.size() != a->traces.size())
      throw std::invalid_argument("--label is given " + std::to_string(a->labels.size()) +
                                  " times for " + std::to_string(a->traces.size()) + " traces");
    std::vector<std::string> labels = a->labels;
    for (std::size_t i = labels.size(); i < a->traces.size(); ++i) labels.push_back(a->traces[i]);
    std::vector<report::DataTable> tables;
    for (const std::string& trace : a->traces) tables.push_back(report::read_trace(trace));
    report::plot_traces(a->out, a->title, tables, labels);
    std::cout << "wrote " << a->out << "\n";
    exit_code = 0;
  });
}

}  // namespace tvsolve::cli
