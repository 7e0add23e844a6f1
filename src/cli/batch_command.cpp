// `tvsolve batch`: many runs of one run description in parallel — Monte-Carlo
// seeds (--runs) and/or a grid over settings (--grid) — a summary on stdout,
// one CSV row per run (--out), a progress bar when stderr is a terminal.
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/report/interrupts.hpp"
#include "tvsolve/experiments/batch.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/progress_bar.hpp"

#include <iostream>
#include <memory>

namespace tvsolve::cli {
namespace {

struct BatchArgs {
  RunFlags run;
  long runs = 1;
  std::vector<std::string> grid;
  int threads = 0;
  std::string out;
  CLI::App* cmd = nullptr;
};

void run(BatchArgs& a, int& exit_code) {
  const Plugins& plugins = plugin_set();
  BatchSpec spec;
  // The run's flags without its plugin settings: those are placed at each grid
  // point, once its problem, stepper and backend are known.
  RunFlags flags = a.run;
  flags.settings = PluginFlags{};
  spec.base = flags.resolve_spec(plugins, *a.cmd);
  a.run.settings.check_clashes(*a.cmd, plugins, spec.base);
  spec.settings = a.run.settings.collect();
  for (const std::string& text : a.grid) spec.grid.push_back(parse_grid_axis(text));
  report::OutputPlan().output("--out file", a.out).check();  // before the runs, not after
  spec.runs = a.runs;
  spec.threads = a.threads;
  spec.interrupt = &report::interrupt_flag();
  report::ProgressBar bar("batch", 0, "runs");
  if (bar.enabled()) spec.progress = bar.tracker();

  report::handle_signals(true);  // the first SIGINT stops the batch after the runs under way
  const BatchResult result = run_batch(plugins, spec);
  report::handle_signals(false);  // while the rows are written, a signal removes their temporary
  bar.finish();

  if (!a.out.empty()) report::write_file_atomically(a.out, batch_csv(result));
  std::cout << batch_summary(result) << "\n";
  if (!a.out.empty()) std::cout << "  one row per run written to " << a.out << "\n";
  // Runs that diverge are results of the batch, not errors; an interrupt is.
  exit_code = report::interrupt_flag().load() ? process_exit_code(RunStatus::Interrupted) : 0;
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "many runs in parallel: Monte-Carlo seeds (--runs) and a grid over settings (--grid)");
  args->cmd = cmd;
  args->run.add_to(*cmd);
  cmd->add_option("--runs", args->runs, "runs per grid point, seeds --seed, --seed + 1, ...")
      ->transform(count_of<long>())
      ->capture_default_str();
  cmd->add_option("--grid", args->grid,
                  "KEY=V1,V2,... repeatable (product of all): problem, stepper, backend, dt, t0, "
                  "tf, noise.P or noiseN.P (parameter P of a --noise term), or a plugin setting");
  cmd->add_option("--threads", args->threads, "threads (0: all cores)")
      ->transform(count_of<int>())
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "write one CSV row per run: index,seed,<grid keys>,status,mssre,actpu");
  args->run.settings.add_to(*cmd, plugin_set());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });
}

}  // namespace tvsolve::cli
