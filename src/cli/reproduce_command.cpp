// `tvsolve reproduce NAME`: the flags become the experiment's options; the
// experiment (experiments/) computes, assesses and renders; the report layer
// writes. Nothing here knows what an experiment measures.
#include "commands.hpp"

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

struct Output {
  std::string out;
  bool plots = true;
};

// One reproduction's command: its options with the common flags on them, and
// a function from options to the exit code.
template <class Options>
struct Command {
  Options options;
  Output output;
};

template <class Options>
std::shared_ptr<Command<Options>> add_command(CLI::App& reproduce, const std::string& name,
                                              const std::string& description,
                                              const std::string& default_out, CLI::App** app) {
  auto cmd = std::make_shared<Command<Options>>();
  cmd->output.out = default_out;
  CLI::App* sub = reproduce.add_subcommand(name, description);
  sub->add_option("--out", cmd->output.out, "output folder")->capture_default_str();
  sub->add_option("--backend", cmd->options.backend, "pseudo-inverse backend")
      ->capture_default_str();
  sub->add_option("--seed", cmd->options.seed, "seed of the random noise")->capture_default_str();
  sub->add_flag("!--no-plots", cmd->output.plots, "skip the gnuplot figures");
  *app = sub;
  return cmd;
}

// Compute, assess, render, print, write: the same for every reproduction.
template <class Options, class Compute, class Assess, class Render>
auto run_reproduction(const Command<Options>& cmd, Compute compute, Assess assess, Render render) {
  if (cmd.output.plots && !report::gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  const auto results = compute(builtin_plugins(), cmd.options);
  const report::Report rep = render(results, assess(results));
  std::cout << rep.console;
  report::write_report(rep, cmd.output.out, cmd.output.plots);
  std::cout << report::written_text(rep, cmd.output.out, cmd.output.plots) << "\n";
  return results;
}

}  // namespace

void add_reproduce_commands(CLI::App& app, int& exit_code) {
  CLI::App* reproduce = app.add_subcommand("reproduce", "reproduce an experiment of the seed papers");
  reproduce->require_subcommand(1);
  CLI::App* sub = nullptr;

  auto table1 = add_command<Table1Options>(*reproduce, "table1", "seed 000 Table I and Figs. 3-6",
                                           "out/table1", &sub);
  sub->add_option("--gain", table1->options.gain, "theta = eta")->capture_default_str();
  sub->callback([table1, &exit_code] {
    const auto r = run_reproduction(*table1, compute_table1, assess_table1, render_table1);
    exit_code = exit_code_for(r.first_failure());
  });

  auto puma = add_command<Puma560Options>(
      *reproduce, "puma560", "seed 000 Figs. 7-10 and Table II: PUMA 560 on the tricuspid path",
      "out/results", &sub);
  sub->callback([puma] { run_reproduction(*puma, compute_puma560, assess_puma560, render_puma560); });

  auto panda = add_command<PandaCloverOptions>(
      *reproduce, "panda-clover",
      "seed 000 Fig. 11 in simulation: Franka Panda, four-leaf clover, w = k*dt/T", "out/results",
      &sub);
  sub->callback([panda] {
    run_reproduction(*panda, compute_panda_clover, assess_panda_clover, render_panda_clover);
  });

  auto butterfly = add_command<SerialButterflyOptions>(
      *reproduce, "serial-butterfly",
      "seed 001 Figs. 1-2: redundant arm, butterfly path, constant bias 2", "out/results", &sub);
  sub->callback([butterfly] {
    run_reproduction(*butterfly, compute_serial_butterfly, assess_serial_butterfly,
                     render_serial_butterfly);
  });

  auto stewart = add_command<StewartOptions>(
      *reproduce, "stewart",
      "seed 001 Figs. 3-5: Gough-Stewart platform, cylindrical path, three noises", "out/results",
      &sub);
  sub->callback([stewart] { run_reproduction(*stewart, compute_stewart, assess_stewart, render_stewart); });
}

}  // namespace tvsolve::cli
