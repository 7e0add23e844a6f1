// `tvsolve plot A.csv B.csv … --out FILE.png`: traces of earlier runs, overlaid.
#include "commands.hpp"

#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/run_figure.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve::cli {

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
