// qp: the KKT system of min ½ xᵀQx + cᵀx s.t. Ax = b. Finite-difference derivatives, the exact
// solution and its derivative at several sizes, that it is the constrained minimizer, and a
// tracker that follows it.
#include "fd_check.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/qp.hpp"
#include "tvsolve/run_spec.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve;

namespace {

std::unique_ptr<Problem> make(Config config) { return builtin_plugins().problem("qp", config); }

const QuadraticProgram& as_qp(const Problem& p) { return dynamic_cast<const QuadraticProgram&>(p); }

}  // namespace

TVSOLVE_FD_CHECK("qp", [] { return make(Config().set("n", 7).set("m", 3).set("seed", 4)); },
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("qp, as many constraints as variables",
                 [] { return make(Config().set("n", 4).set("m", 4)); }, tvsolve_test::normal_state)

TEST_CASE("qp: the exact solution solves the KKT system and its derivative is d/dt of it",
          "[problem][qp]") {
  for (const auto& [n, m] : {std::pair<int, int>{1, 1}, {6, 3}, {40, 20}, {200, 50}}) {
    const auto problem = make(Config().set("n", n).set("m", m).set("seed", 3));
    const auto& qp = as_qp(*problem);
    INFO(problem->name());
    REQUIRE(problem->rows() == n + m);
    REQUIRE(problem->cols() == n + m);
    for (const double t : {0.0, 1.3, 7.9}) {
      const Eigen::VectorXd z = problem->exact_solution(t);
      Evaluation e;
      prepare_evaluation(*problem, e);
      EvalRequest all;
      all.jacobian = all.time_derivative = true;
      problem->evaluate(z, t, all, e);
      CHECK(e.f.lpNorm<Eigen::Infinity>() <= 1e-10 * std::max(1.0, z.lpNorm<Eigen::Infinity>()));
      const double h = 1e-6;
      const Eigen::VectorXd fd = (problem->exact_solution(t + h) - problem->exact_solution(t - h)) / (2 * h);
      const Eigen::VectorXd z_dot = qp.exact_derivative(t);
      CHECK((z_dot - fd).lpNorm<Eigen::Infinity>() <= 1e-6 * std::max(1.0, z_dot.lpNorm<Eigen::Infinity>()));
      // d/dt f(z*(t), t) = J ż* + f_t = 0.
      CHECK((e.J_f_x * z_dot + e.f_t).lpNorm<Eigen::Infinity>() <=
            1e-9 * std::max(1.0, e.f_t.lpNorm<Eigen::Infinity>()));
    }
  }
}

TEST_CASE("qp: Q >= I/2, sigma_min(A) >= 1/2, and x* is the constrained minimizer",
          "[problem][qp]") {
  const auto problem = make(Config().set("n", 12).set("m", 5).set("seed", 9));
  const auto& qp = as_qp(*problem);
  const int n = qp.variables(), m = qp.constraints();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  for (const double t : {0.0, 2.2, 5.0}) {
    Eigen::MatrixXd K(n + m, n + m);
    Eigen::VectorXd r(n + m);
    qp.P(t, K);
    qp.q(t, r);
    const Eigen::MatrixXd Q = K.topLeftCorner(n, n), A = K.bottomLeftCorner(m, n);
    CHECK(Q == Q.transpose());
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues().minCoeff() >= 0.5);
    CHECK(Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues().minCoeff() >= 0.5);
    const Eigen::VectorXd x = problem->exact_solution(t).head(n);
    const Eigen::VectorXd c = -r.head(n), b = r.tail(m);
    CHECK((A * x - b).lpNorm<Eigen::Infinity>() <= 1e-12 * std::max(1.0, b.lpNorm<Eigen::Infinity>()));
    const auto objective = [&](const Eigen::VectorXd& y) { return 0.5 * y.dot(Q * y) + c.dot(y); };
    // Feasible directions d (A d = 0): the objective grows by ½ dᵀQd, the first-order term vanishes.
    const Eigen::MatrixXd Z = Eigen::FullPivLU<Eigen::MatrixXd>(A).kernel();
    REQUIRE(Z.cols() == n - m);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd a(Z.cols());
      for (Eigen::Index i = 0; i < a.size(); ++i) a[i] = normal(rng);
      const Eigen::VectorXd d = 0.1 * Z * a;
      CHECK(objective(x + d) - objective(x) == Approx(0.5 * d.dot(Q * d)).epsilon(1e-8));
      CHECK(objective(x + d) > objective(x));
    }
  }
}

TEST_CASE("qp: ZNN with f_t tracks the solution and multipliers", "[problem][qp]") {
  RunSpec spec;
  spec.problem = "qp";
  spec.problem_settings = Config().set("n", 10).set("m", 4);
  spec.stepper = "znn";
  spec.options.dt = 0.01;
  spec.options.tf = 5;
  const Result r = run(builtin_plugins(), spec);
  REQUIRE(r.summary.status == RunStatus::Completed);
  const auto problem = make(spec.problem_settings);
  const Eigen::VectorXd exact = problem->exact_solution(r.trace.back().t);
  CHECK((r.x_final - exact).lpNorm<Eigen::Infinity>() < 1e-3);
}

TEST_CASE("qp: m > n is refused by its rule", "[problem][qp]") {
  CHECK_THROWS_WITH(make(Config().set("n", 3).set("m", 4)),
                    Catch::Contains("m = 4 constraints exceed the n = 3 variables"));
}
