// The m×n paper system: its derivatives, its sizes, and the linear adapter's checks.
#include "fd_check.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/problems/paper_linear.hpp"

#include <cmath>

using tvsolve_test::normal_state;

TVSOLVE_FD_CHECK("paper-linear 10x11",
                 [] { return tvsolve::builtin_plugins().problem("paper-linear"); }, normal_state)
TVSOLVE_FD_CHECK("paper-linear 7x4",
                 [] { return std::make_unique<tvsolve::PaperLinearSystem>(7, 4); }, normal_state)

TEST_CASE("paper-linear entries follow seed 000 eq. (28)", "[problem]") {
  tvsolve::PaperLinearSystem p(10, 11);
  Eigen::MatrixXd P(10, 11);
  Eigen::VectorXd q(10);
  const double t = 0.7;
  p.P(t, P);
  p.q(t, q);
  // 1-based a, b as in the paper: P_33 = 3 + sin t, P_52 = cos t / 3, P_2,11 = sin t / (2 − 11).
  CHECK(P(2, 2) == Approx(3 + std::sin(t)));
  CHECK(P(4, 1) == Approx(std::cos(t) / 3));
  CHECK(P(1, 10) == Approx(std::sin(t) / (2 - 11)));
  CHECK(q[0] == Approx(std::cos(t)));  // a = 1 odd
  CHECK(q[1] == Approx(std::sin(t)));  // a = 2 even
}

TEST_CASE("the exact solution zeroes the residual", "[problem]") {
  tvsolve::PaperLinearSystem p(10, 11);
  tvsolve::Evaluation eval;
  tvsolve::prepare_evaluation(p, eval);
  for (double t : {0.0, 1.3, 4.0, 9.9}) {
    p.evaluate(p.exact_solution(t), t, {}, eval);
    CHECK(eval.f.norm() < 1e-12);
  }
}

TEST_CASE("bad sizes and dimensions are refused with a message", "[problem][bad-input]") {
  CHECK_THROWS_WITH(tvsolve::PaperLinearSystem(0, 3), Catch::Contains("m = 0"));
  CHECK_THROWS_WITH(tvsolve::builtin_plugins().problem("paper-linear", tvsolve::Config().set("n", "x")),
                    Catch::Contains("'x' is not a number"));
  CHECK_THROWS_WITH(tvsolve::builtin_plugins().problem("nope"),
                    Catch::Contains("unknown problem 'nope'"));

  using tvsolve::FunctionLinearProblem;
  FunctionLinearProblem wrong(
      "wrong", 2, 3, [](double) { return Eigen::MatrixXd::Identity(3, 3); },
      [](double) { return Eigen::VectorXd::Zero(2); },
      [](double) { return Eigen::MatrixXd::Zero(2, 3); },
      [](double) { return Eigen::VectorXd::Zero(2); });
  tvsolve::Evaluation eval;
  tvsolve::prepare_evaluation(wrong, eval);
  CHECK_THROWS_WITH(wrong.evaluate(Eigen::VectorXd::Zero(3), 0.0, {}, eval),
                    Catch::Contains("P(t) is 3x3, expected 2x3"));
}
