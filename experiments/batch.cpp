#include "tvsolve/experiments/batch.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/work_budget.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tvsolve {
namespace {

// One grid point, made and checked before the parallel region.
struct Point {
  RunSpec spec;
  std::vector<std::string> values;  // of the grid axes
  const Problem* problem = nullptr;
  BackendMaker backend;
  Eigen::VectorXd x0;
};

// "noise.P" → (−1, P); "noiseN.P" → (N − 1, P); false for any other key.
bool noise_key(const std::string& key, long& term, std::string& parameter) {
  if (key.rfind("noise", 0) != 0) return false;
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot + 1 == key.size()) return false;
  parameter = key.substr(dot + 1);
  const std::string number = key.substr(5, dot - 5);
  term = number.empty()
             ? -1
             : static_cast<long>(parse_count(number, "grid " + key,
                                             std::numeric_limits<long>::max())) - 1;
  if (!number.empty() && term < 0)
    throw std::invalid_argument("grid " + key + ": noise terms are counted from 1");
  return true;
}

// Sets parameter P of one of spec's noise terms ("KIND:V1,V2" specs).
void set_noise_parameter(const Plugins& plugins, RunSpec& spec, const std::string& key,
                         const std::string& value) {
  long term = -1;
  std::string parameter;
  noise_key(key, term, parameter);
  // Where each term declares the parameter, and the term's values.
  std::vector<long> declaring;
  for (std::size_t i = 0; i < spec.noise.size(); ++i) {
    const std::string kind = spec.noise[i].substr(0, spec.noise[i].find(':'));
    if (plugins.disturbances.contains(kind) && plugins.disturbances.schema(kind).find(parameter))
      declaring.push_back(static_cast<long>(i));
  }
  if (term < 0) {
    if (declaring.size() != 1)
      throw std::invalid_argument(
          "grid " + key + ": " +
          (declaring.empty() ? "no noise term has a parameter '" + parameter + "'"
                             : "several noise terms have '" + parameter +
                                   "': name one, noise1." + parameter + " … noise" +
                                   std::to_string(spec.noise.size()) + "." + parameter));
    term = declaring.front();
  } else if (std::find(declaring.begin(), declaring.end(), term) == declaring.end()) {
    throw std::invalid_argument("grid " + key + ": there is no noise term " +
                                std::to_string(term + 1) + " with a parameter '" + parameter +
                                "' (" + std::to_string(spec.noise.size()) + " terms given)");
  }
  std::string& noise = spec.noise[static_cast<std::size_t>(term)];
  const auto colon = noise.find(':');
  const std::string kind = noise.substr(0, colon);
  const auto& settings = plugins.disturbances.schema(kind).settings();
  std::vector<double> values =
      colon == std::string::npos ? std::vector<double>()
                                 : parse_doubles(noise.substr(colon + 1), "noise '" + noise + "'");
  values.resize(settings.size(), 0.0);  // a short spec is refused later, when it is made
  for (std::size_t i = 0; i < settings.size(); ++i)
    if (settings[i].key == parameter) values[i] = parse_double(value, "grid " + key);
  noise = kind;
  for (std::size_t i = 0; i < values.size(); ++i)
    noise += (i == 0 ? ":" : ",") + format_number(values[i]);
}

bool names_plugin(const std::string& key) {
  return key == "problem" || key == "stepper" || key == "backend";
}

// The point's spec: the plugins first, then what depends on their schemas.
void apply(const Plugins& plugins, const BatchSpec& batch, const std::vector<std::string>& values,
           RunSpec& spec) {
  Config settings = batch.settings;
  for (std::size_t a = 0; a < batch.grid.size(); ++a) {
    const std::string& key = batch.grid[a].key;
    const std::string& value = values[a];
    if (key == "problem") spec.problem = value;
    if (key == "stepper") spec.stepper = value;
    if (key == "backend") spec.backend = value;
  }
  for (std::size_t a = 0; a < batch.grid.size(); ++a) {
    const std::string& key = batch.grid[a].key;
    const std::string& value = values[a];
    long term = 0;
    std::string parameter;
    if (names_plugin(key)) continue;
    if (key == "dt")
      spec.options.dt = parse_double(value, "grid dt");
    else if (key == "t0")
      spec.options.t0 = parse_double(value, "grid t0");
    else if (key == "tf")
      spec.options.tf = parse_double(value, "grid tf");
    else if (noise_key(key, term, parameter))
      set_noise_parameter(plugins, spec, key, value);
    else
      settings.set(key, value);
  }
  assign_settings(plugins, spec, settings);
}

std::string config_text(const Config& config) {
  std::string out;
  for (const auto& [key, value] : config.entries()) out += key + "=" + value + ";";
  return out;
}

// What a problem instance depends on: its name and settings, and the backend
// an inner solve (the Stewart platform's) makes.
std::string problem_key(const RunSpec& spec) {
  return spec.problem + "|" + config_text(spec.problem_settings) + "|" + spec.backend + "|" +
         config_text(spec.backend_settings);
}

std::vector<Point> make_points(const Plugins& plugins, const BatchSpec& spec,
                               std::map<std::string, std::unique_ptr<Problem>>& problems) {
  std::size_t count = 1;
  for (const GridAxis& axis : spec.grid) {
    if (axis.values.empty()) throw std::invalid_argument("grid " + axis.key + ": no values");
    if (spec.settings.has(axis.key))
      throw std::invalid_argument("grid " + axis.key + " and the setting " + axis.key +
                                  " are both given; give one");
    for (const GridAxis& other : spec.grid)
      if (&other != &axis && other.key == axis.key)
        throw std::invalid_argument("grid " + axis.key + " is given twice; give it once");
    count *= axis.values.size();
    if (count > 1000000) throw std::invalid_argument("grid: more than 1e6 grid points");
  }
  std::vector<Point> points(count);
  for (std::size_t p = 0; p < count; ++p) {
    Point& point = points[p];
    point.spec = spec.base;
    point.values = grid_point(spec.grid, p);
    apply(plugins, spec, point.values, point.spec);
    // Every check make_run makes, before any run; the problem is kept once per key.
    RunParts parts = make_run(plugins, point.spec);
    auto& shared = problems[problem_key(point.spec)];
    if (!shared) {
      shared = std::move(parts.problem);
      // Under mpirun grid-linear and bratu are spread over the ranks; a batch spreads its runs.
      if (shared->distribution())
        throw std::invalid_argument("batch: problem '" + shared->name() + "' is spread over the " +
                                    "MPI ranks, and a batch under mpirun spreads its runs instead "
                                    "(run it without mpirun, sharded with --shard K/N)");
      // The distinct problems are all held at once: refused as they add up, not after.
      WorkEstimate held;
      for (const auto& [key, problem] : problems)
        if (problem) held.memory_bytes += estimated_run_bytes(*problem);
      check_work_budget("batch: its " + std::to_string(problems.size()) + " distinct problems",
                        held);
    }
    point.problem = shared.get();
    point.backend = plugins.backend(point.spec.backend, point.spec.backend_settings);
    point.x0 = parts.x0;
  }
  return points;
}

int thread_count(int requested) {
  if (requested < 0)
    throw std::invalid_argument("threads must be >= 0 (0: all cores), got " +
                                std::to_string(requested));
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_max_threads();
#else
  return 1;  // built without OpenMP: one thread whatever was asked
#endif
}

std::string number_text(double v, const char* format) {
  if (std::isnan(v)) return "nan";
  char text[40];
  c_snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

GridAxis parse_grid_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("grid '" + text + "': expected KEY=V1,V2,...");
  GridAxis axis;
  axis.key = text.substr(0, eq);
  const std::string values = text.substr(eq + 1);
  std::size_t start = 0;
  for (;;) {
    const auto comma = values.find(',', start);
    const std::string value =
        values.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (value.find_first_not_of(" \t") == std::string::npos)
      throw std::invalid_argument("grid '" + text + "': a value is blank");
    axis.values.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return axis;
}

std::vector<std::string> grid_point(const std::vector<GridAxis>& grid, std::size_t point) {
  // Row-major: the last axis varies fastest.
  std::vector<std::string> values(grid.size());
  for (std::size_t a = grid.size(); a-- > 0;) {
    values[a] = grid[a].values[point % grid[a].values.size()];
    point /= grid[a].values.size();
  }
  return values;
}

BatchResult run_batch(const Plugins& plugins, const BatchSpec& spec) {
  if (spec.runs < 1)
    throw std::invalid_argument("runs must be >= 1, got " + std::to_string(spec.runs));
  const int threads = thread_count(spec.threads);
  if (spec.slice.stride < 1 || spec.slice.first < 0 || spec.slice.first >= spec.slice.stride)
    throw std::invalid_argument("batch: slice " + std::to_string(spec.slice.first) + " of every " +
                                std::to_string(spec.slice.stride) + " runs does not exist");
  std::map<std::string, std::unique_ptr<Problem>> problems;
  const std::vector<Point> points = make_points(plugins, spec, problems);
  if (static_cast<double>(points.size()) * static_cast<double>(spec.runs) > 1e9)
    throw std::invalid_argument("runs times the grid points exceeds 1e9 runs");
  // The samples of all the runs together, refused up front past the work budget
  // (work_budget.hpp): `--runs 1e7` with `--tf 1e4` is a slip, not a batch.
  // A slice (a shard, a rank's share) is held to the budget for its own runs.
  const long total = static_cast<long>(points.size()) * spec.runs;
  const long mine = spec.slice.count(total);
  WorkEstimate work;
  work.runs = static_cast<double>(std::max(mine, 1L));
  double samples = 0;
  for (const Point& point : points)
    samples += static_cast<double>(point.spec.options.sample_count()) * spec.runs;
  work.samples_per_run = samples / static_cast<double>(total);
  // Memory: each busy thread holds one run (the largest point's, to be safe) beside the
  // shared problems, each about as large as a run's own buffers.
  const double busy = std::min(static_cast<double>(threads), work.runs);
  double per_run = 0, shared = 0;
  for (const auto& [key, problem] : problems) {
    const double bytes = estimated_run_bytes(*problem);
    per_run = std::max(per_run, bytes);
    shared += bytes;
  }
  work.memory_bytes = busy * per_run + shared;
  check_work_budget("batch (" + format_number(busy) + " runs at once, about " +
                        format_bytes(per_run) + " each, beside " + format_bytes(shared) +
                        " of problems; fewer threads hold less)",
                    work);

  BatchResult result;
  for (const GridAxis& axis : spec.grid) result.keys.push_back(axis.key);
  result.threads = threads;
  result.total = total;
  result.slice = spec.slice;
  result.runs.resize(static_cast<std::size_t>(mine));

  const auto start = std::chrono::steady_clock::now();
  std::exception_ptr failure;
  std::mutex mutex;
  long done = 0;
  // The runs are the parallelism: Eigen's own threads stay off inside them.
  const int eigen_threads = Eigen::nbThreads();
  Eigen::setNbThreads(1);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long position = 0; position < mine; ++position) {
    try {
      const long index = spec.slice.index(position);
      const Point& point = points[static_cast<std::size_t>(index / spec.runs)];
      BatchRun& run = result.runs[static_cast<std::size_t>(position)];
      run.index = index;
      run.seed = spec.base.seed + static_cast<std::uint64_t>(index % spec.runs);
      run.point = point.values;
      const auto stepper = plugins.steppers.create(point.spec.stepper, point.spec.gains,
                                                   point.backend);
      const auto disturbance = plugins.disturbance_sum(point.spec.noise, run.seed);
      SimulateOptions options = point.spec.options;
      options.keep_trace = false;
      options.interrupt = spec.interrupt;
      run.summary = simulate(*point.problem, *stepper, *disturbance, point.x0, options).summary;
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
    if (spec.progress) {
      const std::lock_guard<std::mutex> lock(mutex);
      spec.progress(++done, mine);
    }
  }
  Eigen::setNbThreads(eigen_threads);
  if (failure) std::rethrow_exception(failure);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

BatchStatistics statistics(const BatchResult& result) {
  BatchStatistics s;
  std::vector<double> mssre;
  for (const BatchRun& run : result.runs) {
    ++s.runs;
    if (run.summary.status == RunStatus::Completed && std::isfinite(run.summary.mssre))
      mssre.push_back(run.summary.mssre);
    else
      ++s.failures[to_string(run.summary.status)];
  }
  s.completed = static_cast<long>(mssre.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (mssre.empty()) {
    s.mean = s.median = s.max = nan;
    return s;
  }
  double sum = 0.0;
  for (double v : mssre) sum += v;
  s.mean = sum / static_cast<double>(mssre.size());
  std::sort(mssre.begin(), mssre.end());
  const std::size_t half = mssre.size() / 2;
  s.median = mssre.size() % 2 ? mssre[half] : 0.5 * (mssre[half - 1] + mssre[half]);
  s.max = mssre.back();
  return s;
}

std::string batch_csv(const BatchResult& result, bool timings) {
  std::string out = "index,seed";
  for (const std::string& key : result.keys) out += "," + key;
  out += timings ? ",status,mssre,actpu\n" : ",status,mssre\n";
  for (const BatchRun& run : result.runs) {
    out += std::to_string(run.index) + "," + std::to_string(run.seed);
    for (const std::string& value : run.point) out += "," + value;
    out += std::string(",") + to_string(run.summary.status) + "," +
           number_text(run.summary.mssre, "%.17g") +
           (timings ? "," + number_text(run.summary.actpu, "%.3e") : std::string()) + "\n";
  }
  return out;
}

std::string batch_summary(const BatchResult& result) {
  const long runs = static_cast<long>(result.runs.size());
  std::string out = "tvsolve batch: ";
  if (result.slice.stride > 1)
    out += "shard " + std::to_string(result.slice.first + 1) + "/" +
           std::to_string(result.slice.stride) + ", " + std::to_string(runs) + " of " +
           std::to_string(result.total) + " runs";
  else
    out += std::to_string(runs) + " runs";
  const std::string threads =
      std::to_string(result.threads) + " thread" + (result.threads == 1 ? "" : "s");
  out += result.ranks > 1 ? " on " + std::to_string(result.ranks) + " ranks, " + threads + " in all"
                          : " on " + threads;
  out += ", " + number_text(result.wall_seconds, "%.3g") + " s wall\n";
  return out + batch_statistics_text(statistics(result));
}

std::string batch_statistics_text(const BatchStatistics& s) {
  std::string out;
  if (s.completed > 0)
    out += "  MSSRE over the " + std::to_string(s.completed) + " completed runs: mean " +
           number_text(s.mean, "%.4e") + ", median " + number_text(s.median, "%.4e") +
           ", max " + number_text(s.max, "%.4e") + "\n";
  else
    out += "  no run completed\n";
  std::string failures;
  for (const auto& [status, count] : s.failures)
    failures += (failures.empty() ? "" : ", ") + status + " " + std::to_string(count);
  out += "  failures: " + (failures.empty() ? std::string("none") : failures);
  return out;
}

}  // namespace tvsolve
