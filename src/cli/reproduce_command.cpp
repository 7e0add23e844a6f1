// `tvsolve reproduce NAME`: the flags become the experiment's options; the
// experiment (experiments/) computes, assesses and renders; the report layer
// writes. Nothing here knows what an experiment measures.
#include "commands.hpp"
#include "experiment_progress.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/experiments/stewart.hpp"
#include "tvsolve/experiments/table1.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/report.hpp"

#include <iostream>
#include <memory>
#include <stdexcept>

namespace tvsolve::cli {
namespace {

using namespace ::tvsolve::experiments;

// What a reproduction's command fills: the experiment's options and where the report goes.
template <class Options>
struct Reproduction {
  std::string name;  // the progress bar's label
  Options options;
  std::string out;
  bool plots = true;
};

// `reproduce NAME` with the flags every reproduction has; the caller adds its
// own flags and the callback.
template <class Options>
CLI::App* add_flags(CLI::App& reproduce, const std::string& name, const std::string& description,
                    Reproduction<Options>& r) {
  CLI::App* cmd = reproduce.add_subcommand(name, description);
  r.name = name;
  cmd->add_option("--out", r.out, "output folder")->capture_default_str();
  cmd->add_option("--backend", r.options.backend, "pseudo-inverse backend")->capture_default_str();
  cmd->add_option("--seed", r.options.seed, "seed of the random noise")->capture_default_str();
  cmd->add_flag("!--no-plots", r.plots, "skip the gnuplot figures");
  return cmd;
}

// Compute, assess, render, print, write: the same for every reproduction.
template <class Options, class Compute, class Assess, class Render>
auto reproduce(const Reproduction<Options>& r, Compute compute, Assess assess, Render render) {
  if (r.plots && !report::gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  ExperimentProgress progress(r.name);
  const auto results = compute(builtin_plugins(), r.options, progress.callback());
  progress.finish();
  const report::Report rep = render(results, assess(results));
  std::cout << rep.console;
  report::write_report(rep, r.out, r.plots);
  std::cout << report::written_text(rep, r.out, r.plots) << "\n";
  return results;
}

template <class Options>
std::shared_ptr<Reproduction<Options>> make(const std::string& out) {
  auto r = std::make_shared<Reproduction<Options>>();
  r->out = out;
  return r;
}

}  // namespace

void add_reproduce_commands(CLI::App& app, int& exit_code) {
  CLI::App* parent = app.add_subcommand("reproduce", "reproduce an experiment of the seed papers");
  parent->require_subcommand(1);

  auto table1 = make<Table1Options>("out/table1");
  CLI::App* cmd = add_flags(*parent, "table1", "seed 000 Table I and Figs. 3-6", *table1);
  cmd->add_option("--gain", table1->options.gain, "theta = eta")->capture_default_str();
  cmd->callback([table1, &exit_code] {
    const auto results = reproduce(*table1, compute_table1, assess_table1, render_table1);
    exit_code = process_exit_code(results.first_failure());
  });

  // The tracking reproductions: their runs that fail are results, not errors.
  auto puma = make<Puma560Options>("out/results");
  add_flags(*parent, "puma560", "seed 000 Figs. 7-10 and Table II: PUMA 560 on the tricuspid path",
            *puma)
      ->callback([puma] { reproduce(*puma, compute_puma560, assess_puma560, render_puma560); });

  auto panda = make<PandaCloverOptions>("out/results");
  add_flags(*parent, "panda-clover",
            "seed 000 Fig. 11 in simulation: Franka Panda, four-leaf clover, w = k*dt/T", *panda)
      ->callback([panda] {
        reproduce(*panda, compute_panda_clover, assess_panda_clover, render_panda_clover);
      });

  auto butterfly = make<SerialButterflyOptions>("out/results");
  add_flags(*parent, "serial-butterfly",
            "seed 001 Figs. 1-2: redundant arm, butterfly path, constant bias 2", *butterfly)
      ->callback([butterfly] {
        reproduce(*butterfly, compute_serial_butterfly, assess_serial_butterfly,
                  render_serial_butterfly);
      });

  auto stewart = make<StewartOptions>("out/results");
  add_flags(*parent, "stewart",
            "seed 001 Figs. 3-5: Gough-Stewart platform, cylindrical path, three noises", *stewart)
      ->callback(
          [stewart] { reproduce(*stewart, compute_stewart, assess_stewart, render_stewart); });
}

}  // namespace tvsolve::cli
