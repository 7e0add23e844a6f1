// Finite-difference checks of a Problem's J_f_x and f_t, for the tests of a
// problem of your own (installed; no test framework needed). With Catch2,
// tvsolve/testing/fd_check_catch2.hpp makes a test case of it in one line.
//
//     const tvsolve::testing::FdReport r = tvsolve::testing::fd_check(*problem);
//     if (!r.passed) { std::cerr << r.message << "\n"; return 1; }
#pragma once

#include "tvsolve/problem.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <random>
#include <sstream>
#include <string>

namespace tvsolve::testing {

// A standard-normal state, the sampler for problems defined on all of R^n.
inline Eigen::VectorXd normal_state(std::mt19937_64& rng, const Problem& problem) {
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
inline DerivativeErrors derivative_errors(const Problem& problem, const Eigen::VectorXd& x,
                                          double t, double h = 1e-6) {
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
inline double directional_error(const Problem& problem, const Eigen::VectorXd& x, double t,
                                const Eigen::VectorXd& v, double h = 1e-6) {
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

// Where fd_check looks and how strict it is.
struct FdCheckOptions {
  int trials = 50;             // points (x, t)
  double t_min = 0.0, t_max = 10.0;  // t uniform in [t_min, t_max)
  double tolerance = 1e-6;     // on each relative error
  std::uint64_t seed = 12345;  // of the points
  // The sampler of x (default: normal_state).
  std::function<Eigen::VectorXd(std::mt19937_64&, const Problem&)> state = normal_state;
};

struct FdReport {
  bool passed = true;
  DerivativeErrors worst;  // the largest of each error over the trials
  std::string message;     // the first failing trial, with its t and errors ("" when passed)
};

// derivative_errors at `options.trials` points; a trial fails when either error reaches
// the tolerance.
inline FdReport fd_check(const Problem& problem, const FdCheckOptions& options = {}) {
  FdReport report;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> time(options.t_min, options.t_max);
  for (int trial = 0; trial < options.trials; ++trial) {
    const Eigen::VectorXd x = options.state(rng, problem);
    const double t = time(rng);
    const DerivativeErrors e = derivative_errors(problem, x, t);
    report.worst.jacobian = std::max(report.worst.jacobian, e.jacobian);
    report.worst.time_derivative = std::max(report.worst.time_derivative, e.time_derivative);
    // `<`, so that a NaN fails.
    const bool ok = e.jacobian < options.tolerance && e.time_derivative < options.tolerance;
    if (!ok && report.passed) {
      std::ostringstream out;
      out << problem.name() << ": trial " << trial << " at t = " << t << ": J_f_x error "
          << e.jacobian << ", f_t error " << e.time_derivative << " (tolerance "
          << options.tolerance << ")";
      report.passed = false;
      report.message = out.str();
    }
  }
  return report;
}

}  // namespace tvsolve::testing
