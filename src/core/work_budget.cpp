#include "tvsolve/work_budget.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tvsolve {

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int unit = 0;
  while (std::fabs(bytes) >= 1024.0 && unit < 6) {
    bytes /= 1024.0;
    ++unit;
  }
  char text[64];
  c_snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.3g %s", bytes, units[unit]);
  return text;
}

double estimated_run_bytes(const Problem& problem) {
  const double m = problem.rows(), n = problem.cols();
  const bool sparse = problem.storage() == JacobianStorage::Sparse;
  // A stored entry: a double, and for a sparse one its int index (the column pointers are
  // in the vectors' share).
  const double entry = sparse ? 12.0 : 8.0;
  const double entries =
      sparse ? static_cast<double>(problem.jacobian_pattern().nonZeros()) : m * n;
  constexpr double kCopiesOfJ = 4;  // the evaluation's and three of the backend's
  constexpr double kVectors = 20;
  return kCopiesOfJ * entry * entries + kVectors * 8.0 * std::max(m, n);
}

void check_work_budget(const std::string& what, const WorkEstimate& e, const WorkLimits& limits) {
  const auto n = [](double v) { return format_number(v); };
  const double samples = e.samples();
  for (double v : {e.runs, e.samples_per_run, e.memory_bytes, e.output_bytes, samples})
    if (!(std::isfinite(v) && v >= 0))
      throw std::invalid_argument(what + ": the estimate of its work is not a finite count");
  if (samples > limits.samples)
    throw std::invalid_argument(what + " asks for " + n(samples) + " samples (" + n(e.runs) +
                                " runs of " + n(e.samples_per_run) + "), more than the limit of " +
                                n(limits.samples) + "; ask for fewer runs or samples");
  if (e.memory_bytes > limits.memory_bytes)
    throw std::invalid_argument(what + " would hold about " + format_bytes(e.memory_bytes) +
                                " in memory, more than the limit of " +
                                format_bytes(limits.memory_bytes));
  if (e.output_bytes > limits.output_bytes)
    throw std::invalid_argument(what + " would write about " + format_bytes(e.output_bytes) +
                                ", more than the limit of " + format_bytes(limits.output_bytes));
}

}  // namespace tvsolve
