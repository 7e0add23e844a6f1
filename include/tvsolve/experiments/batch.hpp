// Many independent runs of one RunSpec, in parallel (OpenMP): Monte-Carlo
// seeds of its random noise, a grid over its settings, or both. What
// `tvsolve batch` runs (docs/cli.md gives the grammar of the grid).
//
// Each run is sequential and owns its stepper, backend, workspace and
// disturbance; a problem is built once per distinct problem setting and
// shared read-only. Seeds come from the run's index, never from the thread,
// and results are stored by index: the results do not depend on the number
// of threads, bit for bit (ACTPU and wall times are measurements, not results).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tvsolve {

// One axis of the grid: KEY=V1,V2,…. KEY is
//   problem | stepper | backend   the plugin of the run, by name;
//   dt | t0 | tf          the sampling period or the span of every run;
//   noise.P | noiseN.P    parameter P (as `tvsolve list` names it: c, lambda,
//                         half_width, sigma, …) of the N-th noise term of the
//                         base run (1-based; without N, the one term whose
//                         model declares P);
//   anything else         a setting of the base run's problem, stepper or
//                         backend, as `--set KEY=VALUE` gives it (theta, eta,
//                         m, damping, orientation, …).
struct GridAxis {
  std::string key;
  std::vector<std::string> values;  // as text; numbers where the key is numeric
};

// "KEY=V1,V2,…" → an axis; throws std::invalid_argument naming the text.
GridAxis parse_grid_axis(const std::string& text);

struct BatchSpec {
  RunSpec base;                  // every run starts from it
  // Plugin settings (KEY → VALUE, as --set gives them), assigned at each grid
  // point once its problem, stepper and backend are known (assign_settings).
  Config settings;
  std::vector<GridAxis> grid;    // the Cartesian product, first axis slowest; none: one point
  long runs = 1;                 // runs per grid point, with seeds base.seed, base.seed + 1, …
  int threads = 0;               // 0: all the cores OpenMP sees
  // Raised (by a signal handler): the runs still to come stop before their first sample.
  const std::atomic<bool>* interrupt = nullptr;
  // Called after each run with (runs done, runs in all), one call at a time.
  std::function<void(long, long)> progress;
};

struct BatchRun {
  long index = 0;                  // point · runs + replicate
  std::uint64_t seed = 0;          // base.seed + replicate
  std::vector<std::string> point;  // the value of each grid axis
  Summary summary;
};

struct BatchResult {
  std::vector<std::string> keys;  // the grid's keys, in order
  std::vector<BatchRun> runs;     // by index
  int threads = 1;                // threads the runs were shared among
  double wall_seconds = 0.0;
};

// Checks every grid point (plugins, settings, sizes: std::invalid_argument,
// one line) before any run, then runs them all.
BatchResult run_batch(const Plugins& plugins, const BatchSpec& spec);

// MSSRE over the runs that completed, and the others counted by status.
struct BatchStatistics {
  long runs = 0;
  long completed = 0;
  double mean = 0.0, median = 0.0, max = 0.0;  // NaN when no run completed
  std::map<std::string, long> failures;        // status → runs that ended with it
};
BatchStatistics statistics(const BatchResult& result);

// index,seed,<grid keys>,status,mssre,actpu — one row per run, MSSRE with 17
// significant digits (it reads back exactly), ACTPU in seconds.
std::string batch_csv(const BatchResult& result);
// The printed summary: runs, threads, wall time, MSSRE mean/median/max, failures.
std::string batch_summary(const BatchResult& result);

}  // namespace tvsolve
