// TVSOLVE_FD_CHECK(name, make_problem, make_state): a Catch2 (2.x) test case that checks
// J_f_x and f_t of the problem made by `make_problem()` (a std::unique_ptr<tvsolve::Problem>)
// against central differences at 50 points (x, t), x from `make_state(rng, problem)` (e.g.
// tvsolve::testing::normal_state) and t uniform in [0, 10) (tvsolve/testing/fd_check.hpp).
#pragma once

#include "tvsolve/testing/fd_check.hpp"

#include <catch2/catch.hpp>

#include <memory>

#define TVSOLVE_FD_CHECK(NAME, MAKE_PROBLEM, MAKE_STATE)                                   \
  TEST_CASE("finite-difference J_f_x and f_t: " NAME, "[fd][problem]") {                 \
    std::unique_ptr<tvsolve::Problem> problem = (MAKE_PROBLEM)();                         \
    std::mt19937_64 rng(12345);                                                           \
    std::uniform_real_distribution<double> time(0.0, 10.0);                               \
    for (int trial = 0; trial < 50; ++trial) {                                            \
      const Eigen::VectorXd x = (MAKE_STATE)(rng, *problem);                              \
      const double t = time(rng);                                                         \
      const auto err = tvsolve::testing::derivative_errors(*problem, x, t);               \
      INFO("trial " << trial << " at t = " << t);                                         \
      CHECK(err.jacobian < 1e-6);                                                         \
      CHECK(err.time_derivative < 1e-6);                                                  \
    }                                                                                     \
  }
