// What the petsc tests share (tests/test_petsc_*.cpp, tests/mpi/test_mpi_runs.cpp):
// a short noisy run of grid-linear, the comparison of two traces, one solve.
#pragma once

#include "trace_difference.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/sparse.hpp"
#include "tvsolve/simulate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace tvsolve_petsc_test {

using namespace tvsolve;

inline const Plugins& plugins() { return builtin_plugins(); }

// 50 samples of `rule` with `backend` under `noise` (per-row uniform by default:
// every rank's block must read its own rows of it).
inline Result run(const Problem& problem, const std::string& backend, const Config& settings,
                  const std::string& rule = "mni", const std::string& noise = "uniform:0,2") {
  auto stepper = plugins().stepper(rule, {}, backend, settings);
  const auto disturbance = plugins().disturbance(noise, 5);
  SimulateOptions o;
  o.tf = 0.5;
  o.dt = 0.01;
  return simulate(problem, *stepper, *disturbance, problem.default_initial_state(), o);
}

using tvsolve_test::largest_relative_difference;

// One analyze, factorize and solve of `problem`'s J⁺f at x = 0, t = 0.5 (every rank
// of a distributed problem its block).
inline SolveReport solve_once(PseudoInverse& backend, const Problem& problem) {
  Evaluation eval;
  prepare_evaluation(problem, eval);
  problem.evaluate(Eigen::VectorXd::Zero(problem.cols()), 0.5, EvalRequest{true, false}, eval);
  backend.set_distribution(problem.distribution());
  backend.analyze(eval.J_f_x_sparse);
  if (backend.factorize(eval.J_f_x_sparse) != FactorStatus::Ok) {
    SolveReport failed;
    failed.converged = false;
    return failed;
  }
  Eigen::VectorXd dx(problem.cols());
  return backend.solve(eval.f, dx);
}

inline GridLinearOptions grid(GridKind kind, long n) {
  GridLinearOptions o;
  o.n = n;
  o.kind = kind;
  return o;
}

}  // namespace tvsolve_petsc_test
