// `tvsolve batch`: many runs of one run description in parallel — Monte-Carlo
// seeds (--runs) and/or a grid over settings (--grid) — a summary on stdout,
// one CSV row per run (--out), a progress bar when stderr is a terminal.
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/batch.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

namespace tvsolve::cli {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }

struct BatchArgs : RunFlags {
  long runs = 1;
  std::vector<std::string> grid;
  int threads = 0;
  std::string out;
};

// "[#######.............]  35% 350/1000 runs", redrawn in place at most every
// 0.1 s and at the end.
class ProgressBar {
 public:
  void operator()(long done, long total) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total);
    std::fprintf(stderr, "\r[%.*s%.*s] %3ld%% %ld/%ld runs", filled,
                 "##############################", kWidth - filled,
                 "..............................", 100 * done / total, done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::chrono::steady_clock::time_point last_{};
};

void run(BatchArgs& a, int& exit_code) {
  const Plugins& plugins = builtin_plugins();
  read_run_flags(a);
  BatchSpec spec;
  spec.base = a.spec;
  spec.settings = a.settings.collect();
  for (const std::string& text : a.grid) spec.grid.push_back(parse_grid_axis(text));
  spec.runs = a.runs;
  spec.threads = a.threads;
  spec.interrupt = &interrupted;
  ProgressBar bar;
  if (isatty(STDERR_FILENO)) spec.progress = [&bar](long done, long total) { bar(done, total); };

  interrupted.store(false);
  const auto previous = std::signal(SIGINT, on_interrupt);
  BatchResult result;
  try {
    result = run_batch(plugins, spec);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);

  if (!a.out.empty()) write_file_atomically(a.out, batch_csv(result));
  std::cout << batch_summary(result) << "\n";
  if (!a.out.empty()) std::cout << "  one row per run written to " << a.out << "\n";
  // Runs that diverge are results of the batch, not errors; an interrupt is.
  exit_code = interrupted.load() ? exit_code_for(RunStatus::Interrupted) : 0;
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "many runs in parallel: Monte-Carlo seeds (--runs) and a grid over settings (--grid)");
  add_run_flags(*cmd, *args);
  cmd->add_option("--runs", args->runs, "runs per grid point, seeds --seed, --seed + 1, ...")
      ->capture_default_str();
  cmd->add_option("--grid", args->grid,
                  "KEY=V1,V2,... repeatable (product of all): problem, stepper, backend, dt, t0, "
                  "tf, noise.P or noiseN.P (parameter P of a --noise term), or a plugin setting");
  cmd->add_option("--threads", args->threads, "threads (0: all cores)")->capture_default_str();
  cmd->add_option("--out", args->out,
                  "write one CSV row per run: index,seed,<grid keys>,status,mssre,actpu");
  args->settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] { run(*args, exit_code); });
}

}  // namespace tvsolve::cli
