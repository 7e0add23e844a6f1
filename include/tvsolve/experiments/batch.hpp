// Many independent runs of one RunSpec, in parallel (OpenMP): Monte-Carlo
// seeds of its random noise, a grid over its settings, or both. What
// `tvsolve batch` runs (docs/cli.md gives the grammar of the grid).
//
// Each run is sequential and owns its stepper, backend, workspace and
// disturbance; a problem is built once per distinct problem setting and
// shared read-only. Seeds come from the run's index, never from the thread,
// and results are stored by index: the results do not depend on the number
// of threads, bit for bit (ACTPU and wall times are measurements, not results).
// A process may run a slice of the runs (BatchSlice): a shard of a Slurm job
// array, or one MPI rank's share (batch_shards.hpp, batch_ranks.hpp).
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

// The runs of a batch that one process runs: those whose index i has
// i mod stride == first. Round-robin rather than blocks, so that grid points of
// unequal cost (a grid over tf, over m) are spread evenly over the slices.
struct BatchSlice {
  long first = 0, stride = 1;  // all the runs
  bool operator==(const BatchSlice& other) const {
    return first == other.first && stride == other.stride;
  }
  // The runs of a batch of `total` that it holds.
  long count(long total) const { return total > first ? (total - first - 1) / stride + 1 : 0; }
  long index(long position) const { return first + position * stride; }  // of its position-th
  // Its `part`-th of `parts` slices (the ranks of one shard): again round-robin.
  BatchSlice part(long part, long parts) const { return {first + part * stride, stride * parts}; }
};

// The axes' values at grid point `point` (numbered with the last axis varying fastest).
std::vector<std::string> grid_point(const std::vector<GridAxis>& grid, std::size_t point);

struct BatchSpec {
  RunSpec base;                  // every run starts from it
  // Plugin settings (KEY → VALUE, as --set gives them), assigned at each grid
  // point once its problem, stepper and backend are known (assign_settings).
  Config settings;
  std::vector<GridAxis> grid;    // the Cartesian product, first axis slowest; none: one point
  long runs = 1;                 // runs per grid point, with seeds base.seed, base.seed + 1, …
  int threads = 0;               // 0: all the cores OpenMP sees
  BatchSlice slice;              // the runs this process runs (default all)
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
  std::vector<BatchRun> runs;     // the slice's runs, by index
  long total = 0;                 // runs in the whole batch
  BatchSlice slice;               // which of them `runs` holds
  int threads = 1;                // threads the runs were shared among (on each rank)
  int ranks = 1;                  // processes (MPI ranks) they were spread over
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
// Its lines of the printed summary: "  MSSRE over the N completed runs: …", "  failures: …".
std::string batch_statistics_text(const BatchStatistics& statistics);

// index,seed,<grid keys>,status,mssre — one row per run, MSSRE with 17 significant
// digits (it reads back exactly): the same bytes for any threads, ranks or shards.
// With `timings`, an actpu column too (seconds; a measurement, different each time).
std::string batch_csv(const BatchResult& result, bool timings = false);
// The printed summary: runs (of a shard: of how many), ranks and threads, wall time,
// MSSRE mean/median/max, failures.
std::string batch_summary(const BatchResult& result);

}  // namespace tvsolve
