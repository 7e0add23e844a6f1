// `tvsolve batch`: many runs of one description — Monte-Carlo seeds (--runs), a grid (--grid) —
// over the threads of each MPI rank, or one shard (--shard K/N); `batch-merge` joins shards.
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/batch_job.hpp"

#include <iostream>
#include <memory>

namespace tvsolve::cli {
namespace {

struct BatchArgs {
  RunFlags run;
  long runs = 1;
  std::vector<std::string> grid, merged;
  int threads = 0;
  bool timings = false;
  std::string out, shard;
  CLI::App* cmd = nullptr;
};

void run(BatchArgs& a, int& exit_code) {
  const Plugins& plugins = plugin_set();
  BatchJob job;
  job.processes = run_processes();  // under mpirun the ranks share the runs
  std::exception_ptr refused;
  try {
    // The run's flags without its plugin settings: those are placed at each grid
    // point, once its problem, stepper and backend are known.
    RunFlags flags = a.run;
    flags.settings = PluginFlags{};
    job.spec.base = flags.resolve_spec(plugins, *a.cmd);
    a.run.settings.check_clashes(*a.cmd, plugins, job.spec.base);
    job.spec.settings = a.run.settings.collect();
    for (const std::string& text : a.grid) job.spec.grid.push_back(parse_grid_axis(text));
    job.spec.runs = a.runs;
    job.spec.threads = a.threads;
    job.out = a.out;
    job.timings = a.timings;
    job.shard = a.shard;
  } catch (...) {
    refused = std::current_exception();
  }
  exit_code = run_batch_job(plugins, std::move(job), refused, std::cout);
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
  cmd->add_option("--out", args->out, "one CSV row per run: index,seed,<grid keys>,status,mssre");
  cmd->add_flag("--timings", args->timings, "add an actpu column to --out (a measurement)");
  cmd->add_option("--shard", args->shard, "K/N: run the K-th (1 to N) of N slices of the runs");
  args->run.settings.add_to(*cmd, plugin_set());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });

  CLI::App* merge = app.add_subcommand("batch-merge", "join the CSV files of a batch's shards");
  merge->add_option("shards", args->merged, "the files of --shard 1/N ... N/N")->required();
  merge->add_option("--out", args->out, "the merged CSV")->required();
  merge->callback([args, &exit_code] {
    merge_batch_job(args->merged, args->out, std::cout);
    exit_code = 0;
  });
}

}  // namespace tvsolve::cli
