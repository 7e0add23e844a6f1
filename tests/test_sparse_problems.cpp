// The sparse families: derivatives against finite differences (without a
// dense J), exact solutions, the properties each kind promises, sizes, and
// the same bits on 1 and 2 threads.
#include "fd_check.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/sparse.hpp"

#include <catch2/catch.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>

using namespace tvsolve;

namespace {

std::unique_ptr<Problem> make(const std::string& name, Config config) {
  return builtin_plugins().problem(name, config);
}

auto maker(const std::string& name, Config config) {
  return [name, config] { return make(name, config); };
}

// Bratu's e^u asks for states of moderate size.
Eigen::VectorXd half_normal_state(std::mt19937_64& rng, const Problem& problem) {
  return 0.5 * tvsolve_test::normal_state(rng, problem);
}

Evaluation evaluated(const Problem& problem, const Eigen::VectorXd& x, double t) {
  Evaluation eval;
  prepare_evaluation(problem, eval);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  problem.evaluate(x, t, all, eval);
  return eval;
}

// Test-only: small J made dense to read its singular values.
Eigen::VectorXd singular_values(const Eigen::SparseMatrix<double>& J) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(J)).singularValues();
}

}  // namespace

TVSOLVE_FD_CHECK("grid-linear well 2-D", maker("grid-linear", Config().set("n", 64)),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("grid-linear well 3-D, square",
                 maker("grid-linear", Config().set("n", 64).set("dim", 3).set("ratio", 1.0)),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("grid-linear laplacian 2-D",
                 maker("grid-linear", Config().set("n", 84).set("kind", "laplacian")),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("grid-linear laplacian 3-D, m below the nodes",
                 maker("grid-linear",
                       Config().set("n", 150).set("dim", 3).set("kind", "laplacian").set("m", 20)),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("bratu", maker("bratu", Config().set("n", 49).set("lambda", 2.0)), half_normal_state)

TEST_CASE("sparse families: J v against finite differences at a larger size", "[fd][sparse]") {
  std::mt19937_64 rng(77);
  for (const auto& [name, config] : {std::pair<std::string, Config>{"grid-linear", Config().set("n", 20000)},
                                     {"grid-linear", Config().set("n", 20000).set("kind", "laplacian").set("dim", 3)},
                                     {"bratu", Config().set("n", 10000)}}) {
    const auto problem = make(name, config);
    INFO(problem->name());
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd x = half_normal_state(rng, *problem);
      const Eigen::VectorXd v = tvsolve_test::normal_state(rng, *problem);
      CHECK(tvsolve_test::directional_error(*problem, x, 0.3 + trial, v) < 1e-6);
    }
  }
}

TEST_CASE("sparse families: the exact solution has zero residual", "[sparse][problem]") {
  for (const auto& [name, config] :
       {std::pair<std::string, Config>{"grid-linear", Config().set("n", 400)},
        {"grid-linear", Config().set("n", 400).set("kind", "laplacian")},
        {"grid-linear", Config().set("n", 512).set("dim", 3).set("m", 300)},
        {"bratu", Config().set("n", 400)}}) {
    const auto problem = make(name, config);
    INFO(problem->name());
    REQUIRE(problem->has_exact_solution());
    REQUIRE(problem->storage() == JacobianStorage::Sparse);
    for (const double t : {0.0, 0.7, 3.1}) {
      const Eigen::VectorXd x = problem->exact_solution(t);
      const Evaluation eval = evaluated(*problem, x, t);
      CHECK(eval.f.cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, x.cwiseAbs().maxCoeff()));
      // Moving along x*(t): d/dt f(x*(t), t) = J ẋ* + f_t = 0.
      const double h = 1e-6;
      const Eigen::VectorXd x_dot = (problem->exact_solution(t + h) - problem->exact_solution(t - h)) / (2 * h);
      const Eigen::VectorXd total = eval.J_f_x_sparse * x_dot + eval.f_t;
      CHECK(total.cwiseAbs().maxCoeff() <= 1e-6 * std::max(1.0, eval.f_t.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("grid-linear: n is rounded to the grid, m follows the ratio or the setting", "[sparse][problem]") {
  const auto well = make("grid-linear", Config().set("n", 1000));
  CHECK(well->cols() == 32 * 32);  // 1024 is nearer to 1000 than 31^2 = 961
  CHECK(well->rows() == 512);
  const auto cube = make("grid-linear", Config().set("n", 1000).set("dim", 3).set("m", 10));
  CHECK(cube->cols() == 1000);
  CHECK(cube->rows() == 10);
  // laplacian: unknowns on the 2 s (s + 1) edges, equations on the s^2 nodes.
  const auto lap = make("grid-linear", Config().set("n", 1000).set("kind", "laplacian"));
  CHECK(lap->cols() == 2 * 22 * 23);
  CHECK(lap->rows() == 22 * 22);
  CHECK(make("grid-linear", Config().set("n", 1000000))->cols() == 1000000);
}

TEST_CASE("grid-linear well: sigma_min(P) >= 1 at every t and size", "[sparse][problem]") {
  for (const auto& config : {Config().set("n", 100), Config().set("n", 225).set("ratio", 1.0),
                             Config().set("n", 125).set("dim", 3).set("ratio", 0.8)}) {
    const auto problem = make("grid-linear", config);
    for (const double t : {0.0, 0.4, 1.9, 4.0, 8.5}) {
      const Evaluation eval = evaluated(*problem, Eigen::VectorXd::Zero(problem->cols()), t);
      const Eigen::VectorXd s = singular_values(eval.J_f_x_sparse);
      INFO(problem->name() << " at t = " << t);
      CHECK(s.minCoeff() >= 1.0);
      CHECK(s.maxCoeff() <= 5.0);
    }
  }
}

TEST_CASE("grid-linear laplacian: P P^T is a weighted grid Laplacian whose condition grows like n",
          "[sparse][problem]") {
  std::vector<double> conditions;
  for (const long side : {8, 16}) {
    const auto problem =
        make("grid-linear", Config().set("n", 2 * side * (side + 1)).set("kind", "laplacian"));
    REQUIRE(problem->rows() == side * side);
    const Evaluation eval = evaluated(*problem, Eigen::VectorXd::Zero(problem->cols()), 1.3);
    const Eigen::SparseMatrix<double> G = eval.J_f_x_sparse * eval.J_f_x_sparse.transpose();
    const Eigen::MatrixXd dense(G);
    // Symmetric, non-positive off the diagonal, at most 4 neighbors (5 points), and weakly
    // diagonally dominant: rows of interior nodes sum to 0, rows of boundary nodes to more.
    CHECK((dense - dense.transpose()).cwiseAbs().maxCoeff() == 0.0);
    for (Eigen::Index i = 0; i < dense.rows(); ++i) {
      int neighbors = 0;
      for (Eigen::Index j = 0; j < dense.cols(); ++j)
        if (j != i && dense(i, j) != 0) {
          CHECK(dense(i, j) < 0);
          ++neighbors;
        }
      CHECK(neighbors <= 4);
      const long x = i % side, y = i / side;
      const bool boundary = x == 0 || y == 0 || x == side - 1 || y == side - 1;
      const double sum = dense.row(i).sum();
      if (boundary)
        CHECK(sum > 0.1);
      else
        CHECK(std::abs(sum) <= 1e-12 * dense(i, i));
    }
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
    conditions.push_back(eig.maxCoeff() / eig.minCoeff());
  }
  // Four times the nodes: about four times the condition number (h^-2).
  CHECK(conditions[1] / conditions[0] > 3.0);
  CHECK(conditions[1] / conditions[0] < 5.0);
}

TEST_CASE("sparse families: sizes beyond memory or the kind are refused with the estimate",
          "[sparse][problem][bad-input]") {
  CHECK_THROWS_WITH(make("grid-linear", Config().set("n", 1000000000)),
                    Catch::Contains("would need about") && Catch::Contains("GB") &&
                        Catch::Contains("limit of 16.0 GB"));
  CHECK_THROWS_WITH(make("bratu", Config().set("n", 2000000000)), Catch::Contains("would need about"));
  CHECK_THROWS_WITH(make("grid-linear", Config().set("n", 100).set("m", 101)),
                    Catch::Contains("exceeds the 100 equations kind=well"));
  CHECK_THROWS_WITH(make("grid-linear", Config().set("n", 84).set("kind", "laplacian").set("m", 50)),
                    Catch::Contains("one per grid node"));
  CHECK_THROWS_WITH(make("grid-linear", Config().set("dim", 4)), Catch::Contains("dim"));
  CHECK_THROWS_WITH(make("grid-linear", Config().set("kind", "hard")), Catch::Contains("kind"));
}

TEST_CASE("sparse families: the evaluation is the same, bit for bit, on 1 and 2 threads",
          "[sparse][problem][openmp][parallel]") {
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  for (const auto& [name, config] :
       {std::pair<std::string, Config>{"grid-linear", Config().set("n", 40000)},
        {"grid-linear", Config().set("n", 40000).set("kind", "laplacian")},
        {"bratu", Config().set("n", 40000)}}) {
    const auto problem = make(name, config);
    std::mt19937_64 rng(5);
    const Eigen::VectorXd x = half_normal_state(rng, *problem);
    omp_set_num_threads(1);
    const Evaluation one = evaluated(*problem, x, 0.9);
    omp_set_num_threads(2);
    const Evaluation two = evaluated(*problem, x, 0.9);
    INFO(problem->name());
    CHECK(one.f == two.f);
    CHECK(one.f_t == two.f_t);
    CHECK(Eigen::Map<const Eigen::VectorXd>(one.J_f_x_sparse.valuePtr(), one.J_f_x_sparse.nonZeros()) ==
          Eigen::Map<const Eigen::VectorXd>(two.J_f_x_sparse.valuePtr(), two.J_f_x_sparse.nonZeros()));
  }
  omp_set_num_threads(threads);
#else
  WARN("built without OpenMP: one thread only");
#endif
}

TEST_CASE("sparse families: prepare_evaluation holds no dense m x n object", "[sparse][problem]") {
  const auto problem = make("grid-linear", Config().set("n", 250000));
  Evaluation eval;
  prepare_evaluation(*problem, eval);
  CHECK(eval.J_f_x.size() == 0);
  CHECK(eval.J_f_x_sparse.nonZeros() < 6 * problem->rows());
  CHECK(eval.J_f_x_sparse.isCompressed());
}
