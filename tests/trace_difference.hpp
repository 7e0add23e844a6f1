// The largest relative difference between the residuals of two runs' traces, sample by
// sample: how the sparse and petsc tests compare two backends (or rank counts) on one run.
#pragma once

#include "tvsolve/simulate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace tvsolve_test {

inline double largest_relative_difference(const tvsolve::Result& a, const tvsolve::Result& b) {
  REQUIRE(a.trace.size() == b.trace.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.trace.size(); ++k)
    worst = std::max(worst, std::abs(a.trace[k].residual - b.trace[k].residual) /
                                std::max(b.trace[k].residual, 1e-300));
  return worst;
}

}  // namespace tvsolve_test
