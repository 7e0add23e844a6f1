// The machine's streaming bandwidth, measured in the run that uses it: STREAM's
// triad a = b + s c over three arrays of `bytes_each` bytes, on the OpenMP
// threads the backends use (the same static schedule as their loops), the best of
// `repetitions`. Bytes moved are counted as STREAM counts them: two arrays read,
// one written (the write-allocate read of a is not counted), so the figure is
// comparable with published STREAM results.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tvsolve_bench {

struct Bandwidth {
  double bytes_per_second = 0.0;
  double array_bytes = 0.0;  // each of the three arrays
  int threads = 1;
  int repetitions = 0;
  double best_seconds = 0.0;
};

// The L3 cache size the system reports (0 when it reports none).
inline long level3_cache_bytes() {
  const long bytes = sysconf(_SC_LEVEL3_CACHE_SIZE);
  return bytes > 0 ? bytes : 0;
}

inline Bandwidth stream_triad(std::size_t bytes_each, int repetitions = 10) {
  const auto size = static_cast<long>(std::max<std::size_t>(bytes_each / sizeof(double), 1));
  std::vector<double> a(static_cast<std::size_t>(size)), b(a.size()), c(a.size());
  double* pa = a.data();
  double* pb = b.data();
  double* pc = c.data();
  // First touch by the threads that will stream the pages (NUMA placement).
#pragma omp parallel for schedule(static)
  for (long i = 0; i < size; ++i) {
    pa[i] = 0.0;
    pb[i] = 1.0 + 1e-9 * static_cast<double>(i);
    pc[i] = 2.0;
  }
  Bandwidth out;
  out.array_bytes = static_cast<double>(size) * sizeof(double);
  out.repetitions = repetitions;
#ifdef _OPENMP
  out.threads = omp_get_max_threads();
#endif
  const double s = 3.0;
  double best = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < size; ++i) pa[i] = pb[i] + s * pc[i];
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r == 0 || seconds < best) best = seconds;
  }
  // Keep the stores observable.
  volatile double sink = pa[size / 2];
  (void)sink;
  out.best_seconds = best;
  out.bytes_per_second = best > 0.0 ? 3.0 * out.array_bytes / best : 0.0;
  return out;
}

}  // namespace tvsolve_bench
