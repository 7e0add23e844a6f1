// The threads of the large dense kernels (normal_equations.cpp), and a loop over tiles that runs
// on them. The work is cut into tiles by the sizes alone, never by the thread count, and each
// tile is computed by one thread with the same operations in the same order as on any other:
// the threads decide only who computes which tile, so the result is the same, bit for bit, on
// any number of threads (tests/test_dense_threads.cpp).
#pragma once

#include <Eigen/Core>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tvsolve::detail {

// OMP_NUM_THREADS (omp_get_max_threads(): all cores by default), but one inside any parallel
// region, active or not: a batch worker's runs are its parallelism (experiments/batch.cpp), and
// a nested team would be allocated anew at every sample.
inline int dense_threads() {
#ifdef _OPENMP
  return omp_get_level() > 0 ? 1 : omp_get_max_threads();
#else
  return 1;
#endif
}

// body(t) for t = 0 … count − 1 on up to `threads` threads. On one thread a plain loop enters no
// OpenMP construct at all (a serialized parallel region, or an orphaned dynamic loop, allocates
// its bookkeeping at every call).
template <class Body>
void for_each_tile(Eigen::Index count, int threads, const Body& body) {
#ifdef _OPENMP
  if (threads > 1 && count > 1) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (Eigen::Index t = 0; t < count; ++t) body(t);
    return;
  }
#endif
  for (Eigen::Index t = 0; t < count; ++t) body(t);
}

// The lower tiles (i ≥ j) of a grid of count × count tiles, by a flat index t = 0 … count(count+1)/2 − 1
// taken column by column: t ↦ (i, j).
inline void lower_tile(Eigen::Index count, Eigen::Index t, Eigen::Index& i, Eigen::Index& j) {
  j = 0;
  while (t >= count - j) {
    t -= count - j;
    ++j;
  }
  i = j + t;
}

}  // namespace tvsolve::detail
