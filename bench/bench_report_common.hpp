// What the benchmark programs' report writers share: the medians they collect, the machine's
// load around a run, and the number formats of the tables.
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tvsolve::bench {

// Collects, per benchmark, the median of its repetitions (or its one run), in nanoseconds: real
// time for the benchmarks `real_time` says yes to (all of them by default), CPU time otherwise.
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  explicit MedianCollector(std::function<bool(const std::string&)> real_time =
                               [](const std::string&) { return true; })
      : real_time_(std::move(real_time)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
      if (!median && !single) continue;
      const std::string name = run.run_name.function_name;
      const double unit = benchmark::GetTimeUnitMultiplier(run.time_unit);  // per second
      ns[name] = (real_time_(name) ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime()) / unit * 1e9;
    }
  }
  std::map<std::string, double> ns;

 private:
  std::function<bool(const std::string&)> real_time_;
};

// Processes runnable now besides this one (/proc/stat's procs_running): unlike the load
// average, which remembers the last minute, it says whether anything competes at this moment.
inline int others_running() {
  std::ifstream in("/proc/stat");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "procs_running" && in >> value) return static_cast<int>(value) - 1;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return -1;
}

// /proc/loadavg's 1, 5 and 15 minute figures.
inline std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}

// A duration in nanoseconds in the unit that suits it: "431 ns", "1.2 µs", "76.3 ms".
inline std::string time_text(double ns) {
  char text[32];
  if (!(ns > 0)) return "—";
  if (ns < 1e3)
    std::snprintf(text, sizeof text, "%.0f ns", ns);
  else if (ns < 1e6)
    std::snprintf(text, sizeof text, "%.3g µs", ns / 1e3);
  else if (ns < 1e9)
    std::snprintf(text, sizeof text, "%.3g ms", ns / 1e6);
  else
    std::snprintf(text, sizeof text, "%.3g s", ns / 1e9);
  return text;
}

// v with `digits` decimals; "—" for a value not measured.
inline std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

}  // namespace tvsolve::bench
