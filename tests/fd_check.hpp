// Finite-difference checks of a Problem's J_f_x and f_t, and the one macro
// that instantiates them for a plugin (manif's lesson: one macro, every plugin).
#pragma once

#include "tvsolve/problem.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <memory>
#include <random>

namespace tvsolve_test {

// A standard-normal state, the sampler for problems defined on all of R^n.
inline Eigen::VectorXd normal_state(std::mt19937_64& rng, const tvsolve::Problem& problem) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd x(problem.cols());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = normal(rng);
  return x;
}

// Largest |analytic − central difference| of J_f_x and f_t at (x, t), each
// relative to max(1, |analytic entries|).
struct DerivativeErrors {
  double jacobian = 0.0;
  double time_derivative = 0.0;
};

// J_f_x column by column against central differences. A sparse J is read
// in place, entry by entry (nothing dense of size m x n is formed), and the
// differences outside its pattern count as errors too.
inline DerivativeErrors derivative_errors(const tvsolve::Problem& problem, const Eigen::VectorXd& x,
                                          double t, double h = 1e-6) {
  using namespace tvsolve;
  Evaluation eval, probe;
  prepare_evaluation(problem, eval);
  prepare_evaluation(problem, probe);
  EvalRequest all;
  all.jacobian = true;
  all.time_derivative = true;
  problem.evaluate(x, t, all, eval);
  const bool sparse = problem.storage() == JacobianStorage::Sparse;
  const Eigen::SparseMatrix<double>& Js = eval.J_f_x_sparse;
  const double scale =
      std::max(1.0, sparse ? (Js.nonZeros() ? Eigen::Map<const Eigen::VectorXd>(Js.valuePtr(),
                                                                                 Js.nonZeros())
                                                  .cwiseAbs()
                                                  .maxCoeff()
                                            : 0.0)
                           : eval.J_f_x.cwiseAbs().maxCoeff());
  const EvalRequest f_only;
  double worst = 0.0;
  Eigen::VectorXd column(problem.rows());
  for (int j = 0; j < problem.cols(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    problem.evaluate(xp, t, f_only, probe);
    column = probe.f;
    problem.evaluate(xm, t, f_only, probe);
    column = (column - probe.f) / (2 * h);
    if (sparse) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(Js, j); it; ++it)
        column[it.row()] -= it.value();
    } else {
      column -= eval.J_f_x.col(j);
    }
    worst = std::max(worst, column.cwiseAbs().maxCoeff());
  }
  problem.evaluate(x, t + h, f_only, probe);
  Eigen::VectorXd fp = probe.f;
  problem.evaluate(x, t - h, f_only, probe);
  Eigen::VectorXd ft_fd = (fp - probe.f) / (2 * h);
  DerivativeErrors out;
  out.jacobian = worst / scale;
  out.time_derivative =
      (eval.f_t - ft_fd).cwiseAbs().maxCoeff() / std::max(1.0, eval.f_t.cwiseAbs().maxCoeff());
  return out;
}

// |J v − (f(x + h v) − f(x − h v)) / 2h|∞ relative to max(1, |J v|∞): the
// check for sizes where n evaluations would be too many. J v comes from a
// sparse J's entries directly.
inline double directional_error(const tvsolve::Problem& problem, const Eigen::VectorXd& x,
                                double t, const Eigen::VectorXd& v, double h = 1e-6) {
  using namespace tvsolve;
  Evaluation eval, probe;
  prepare_evaluation(problem, eval);
  prepare_evaluation(problem, probe);
  EvalRequest jacobian;
  jacobian.jacobian = true;
  problem.evaluate(x, t, jacobian, eval);
  const Eigen::VectorXd Jv = problem.storage() == JacobianStorage::Sparse
                                 ? Eigen::VectorXd(eval.J_f_x_sparse * v)
                                 : Eigen::VectorXd(eval.J_f_x * v);
  problem.evaluate(x + h * v, t, EvalRequest{}, probe);
  const Eigen::VectorXd fp = probe.f;
  problem.evaluate(x - h * v, t, EvalRequest{}, probe);
  const Eigen::VectorXd fd = (fp - probe.f) / (2 * h);
  return (Jv - fd).cwiseAbs().maxCoeff() / std::max(1.0, Jv.cwiseAbs().maxCoeff());
}

}  // namespace tvsolve_test

// TVSOLVE_FD_CHECK(name, make_problem, make_state): checks J_f_x and f_t of the
// problem made by `make_problem()` (a std::unique_ptr<tvsolve::Problem>) against
// central differences at 50 points (x, t), x from `make_state(rng, problem)`
// and t uniform in [0, 10).
#define TVSOLVE_FD_CHECK(NAME, MAKE_PROBLEM, MAKE_STATE)                                   \
  TEST_CASE("finite-difference J_f_x and f_t: " NAME, "[fd][problem]") {                 \
    std::unique_ptr<tvsolve::Problem> problem = (MAKE_PROBLEM)();                         \
    std::mt19937_64 rng(12345);                                                           \
    std::uniform_real_distribution<double> time(0.0, 10.0);                               \
    for (int trial = 0; trial < 50; ++trial) {                                            \
      const Eigen::VectorXd x = (MAKE_STATE)(rng, *problem);                              \
      const double t = time(rng);                                                         \
      const auto err = tvsolve_test::derivative_errors(*problem, x, t);                   \
      INFO("trial " << trial << " at t = " << t);                                         \
      CHECK(err.jacobian < 1e-6);                                                         \
      CHECK(err.time_derivative < 1e-6);                                                  \
    }                                                                                     \
  }
