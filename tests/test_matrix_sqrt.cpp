// matrix-sqrt: X² = A(t). Finite-difference derivatives of the sparse J = I ⊗ X + Xᵀ ⊗ I, the
// principal root and its derivative (the Sylvester equation X Ẋ + Ẋ X = Ȧ) at several sizes,
// and a tracker that finds the principal root from X = I.
#include "fd_check.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/matrix_sqrt.hpp"
#include "tvsolve/run_spec.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve;

namespace {

std::unique_ptr<Problem> make(Config config) {
  return builtin_plugins().problem("matrix-sqrt", config);
}

const MatrixSquareRoot& as_sqrt(const Problem& p) { return dynamic_cast<const MatrixSquareRoot&>(p); }

Eigen::MatrixXd as_matrix(const Eigen::VectorXd& x, int n) {
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
}

}  // namespace

TVSOLVE_FD_CHECK("matrix-sqrt", [] { return make(Config().set("n", 5).set("seed", 2)); },
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("matrix-sqrt 1 x 1", [] { return make(Config().set("n", 1)); },
                 tvsolve_test::normal_state)

TEST_CASE("matrix-sqrt: J is the Kronecker sum I (x) X + X^T (x) I, 2n - 1 entries a column",
          "[problem][matrix-sqrt]") {
  const auto problem = make(Config().set("n", 4).set("seed", 6));
  const int n = 4;
  std::mt19937_64 rng(3);
  const Eigen::VectorXd x = tvsolve_test::normal_state(rng, *problem);
  Evaluation e;
  prepare_evaluation(*problem, e);
  EvalRequest jacobian;
  jacobian.jacobian = true;
  problem->evaluate(x, 0.4, jacobian, e);
  const Eigen::MatrixXd X = as_matrix(x, n), I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd kron(n * n, n * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)  // block (a, b): I_ab X + X_ba I
      kron.block(a * n, b * n, n, n) = I(a, b) * X + X(b, a) * I;
  CHECK((Eigen::MatrixXd(e.J_f_x_sparse) - kron).cwiseAbs().maxCoeff() == 0.0);
  CHECK(e.J_f_x_sparse.nonZeros() == n * n * (2 * n - 1));
}

TEST_CASE("matrix-sqrt: the principal root solves X^2 = A, and its derivative the Sylvester "
          "equation", "[problem][matrix-sqrt]") {
  for (const int n : {1, 2, 5, 12}) {
    const auto problem = make(Config().set("n", n).set("seed", 11));
    const auto& root = as_sqrt(*problem);
    INFO(problem->name());
    for (const double t : {0.0, 2.5, 8.0}) {
      Eigen::MatrixXd A(n, n), A_dot(n, n);
      root.A(t, A);
      root.A_dot(t, A_dot);
      CHECK(A == A.transpose());
      const Eigen::VectorXd d = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues();
      CHECK(d.minCoeff() >= 0.5);
      CHECK(d.maxCoeff() <= 2.5);
      const Eigen::VectorXd x = problem->exact_solution(t);
      const Eigen::MatrixXd X = as_matrix(x, n);
      Evaluation e;
      prepare_evaluation(*problem, e);
      EvalRequest all;
      all.jacobian = all.time_derivative = true;
      problem->evaluate(x, t, all, e);
      CHECK(e.f.lpNorm<Eigen::Infinity>() <= 1e-13);
      // Principal: symmetric positive definite.
      CHECK((X - X.transpose()).cwiseAbs().maxCoeff() <= 1e-14);
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(X).eigenvalues().minCoeff() > 0);
      // Ẋ against finite differences, and X Ẋ + Ẋ X = Ȧ.
      const double h = 1e-6;
      const Eigen::VectorXd x_dot = root.exact_derivative(t);
      const Eigen::VectorXd fd = (problem->exact_solution(t + h) - problem->exact_solution(t - h)) / (2 * h);
      CHECK((x_dot - fd).lpNorm<Eigen::Infinity>() <= 1e-7);
      const Eigen::MatrixXd X_dot = as_matrix(x_dot, n);
      CHECK((X * X_dot + X_dot * X - A_dot).cwiseAbs().maxCoeff() <= 1e-13);
      CHECK((e.J_f_x_sparse * x_dot + e.f_t).lpNorm<Eigen::Infinity>() <= 1e-13);
    }
  }
}

TEST_CASE("matrix-sqrt: NRI from X = I tracks the principal root", "[problem][matrix-sqrt]") {
  RunSpec spec;
  spec.problem = "matrix-sqrt";
  spec.problem_settings = Config().set("n", 6).set("seed", 3);
  spec.stepper = "nri";
  spec.options.dt = 0.01;
  spec.options.tf = 4;
  const Result r = run(builtin_plugins(), spec);
  REQUIRE(r.summary.status == RunStatus::Completed);
  const auto problem = make(spec.problem_settings);
  CHECK(r.trace.front().residual > 0.1);  // X = I is not a root
  const Eigen::VectorXd exact = problem->exact_solution(r.trace.back().t);
  // NRI lags by about Δ |Ẋ|: the principal root, not another one.
  CHECK((r.x_final - exact).lpNorm<Eigen::Infinity>() < 0.02);
}
