// The one way the library spreads a long loop over OpenMP's threads. Internal (never
// installed): only the library's own sources, compiled with OpenMP, include it.
#pragma once

#include "tvsolve/sparse_products.hpp"  // kParallelFrom

namespace tvsolve {

// body(i) for i in [0, n), in static chunks over the threads once n >= kParallelFrom.
// Below it, a plain loop and no OpenMP call at all: `#pragma omp parallel for if(false)`
// still enters libgomp, which allocates a serial team at every region (tests/test_allocations
// found it), so a small sparse problem's sample would allocate.
template <class Body>
void parallel_for(long n, Body&& body) {
  if (n >= kParallelFrom) {
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) body(i);
  } else {
    for (long i = 0; i < n; ++i) body(i);
  }
}

}  // namespace tvsolve
