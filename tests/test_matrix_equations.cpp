// The matrix equations of the problem zoo (docs/zoo.md): derivatives against finite
// differences at several sizes, the exact solutions against independent dense oracles,
// the bounds each family promises, the settings' refusals, MNI's measured O(Δ²) on the
// inverse and Sylvester problems, and the tool running the classic 2 x 2 inverse.
#include "cli_runner.hpp"
#include "fd_check.hpp"
#include "test_properties_common.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/matrix_equations.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace tvsolve;

namespace {

std::unique_ptr<Problem> make(const std::string& name, Config config = {}) {
  return builtin_plugins().problem(name, config);
}

auto maker(const std::string& name, Config config) {
  return [name, config] { return make(name, config); };
}

Evaluation evaluated(const Problem& problem, const Eigen::VectorXd& x, double t) {
  Evaluation eval;
  prepare_evaluation(problem, eval);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  problem.evaluate(x, t, all, eval);
  return eval;
}

// Test-only: J made dense (the sizes here are small).
Eigen::MatrixXd dense_J(const Problem& problem, double t) {
  return Eigen::MatrixXd(evaluated(problem, Eigen::VectorXd::Zero(problem.cols()), t).J_f_x_sparse);
}

// The problem's own exact_solution_rate.
Eigen::VectorXd rate(const Problem& problem, double t) {
  if (auto* p = dynamic_cast<const MatrixEquationProblem*>(&problem)) return p->exact_solution_rate(t);
  FAIL("not a matrix equation: " << problem.name());
  return {};
}

const std::vector<std::pair<std::string, Config>>& sizes() {
  static const std::vector<std::pair<std::string, Config>> all = {
      {"matrix-inverse", Config()},
      {"matrix-inverse", Config().set("family", "random").set("n", 1)},
      {"matrix-inverse", Config().set("family", "random").set("n", 5).set("cond", 100)},
      {"matrix-inverse", Config().set("family", "random").set("n", 24).set("seed", 3)},
      {"pseudo-inverse", Config()},
      {"pseudo-inverse", Config().set("m", 5).set("n", 3).set("cond", 30)},
      {"pseudo-inverse", Config().set("m", 4).set("n", 4)},
      {"pseudo-inverse", Config().set("m", 9).set("n", 20).set("seed", 2)},
      {"pseudo-inverse", Config().set("m", 17).set("n", 6)},
      {"sylvester", Config()},
      {"sylvester", Config().set("m", 1).set("n", 1)},
      {"sylvester", Config().set("m", 2).set("n", 5).set("seed", 4)},
      {"sylvester", Config().set("m", 12).set("n", 9)},
      {"lyapunov", Config()},
      {"lyapunov", Config().set("n", 1)},
      {"lyapunov", Config().set("n", 6).set("seed", 5)},
      {"lyapunov", Config().set("n", 14)},
  };
  return all;
}

}  // namespace

TVSOLVE_FD_CHECK("matrix-inverse zhang", maker("matrix-inverse", Config()), tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("matrix-inverse random n=4",
                 maker("matrix-inverse", Config().set("family", "random").set("n", 4)),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("matrix-inverse random n=7 (odd: one axis stays)",
                 maker("matrix-inverse", Config().set("family", "random").set("n", 7).set("cond", 50)),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("pseudo-inverse 2x4 (row form)", maker("pseudo-inverse", Config()),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("pseudo-inverse 5x3 (column form)",
                 maker("pseudo-inverse", Config().set("m", 5).set("n", 3)), tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("sylvester 3x2", maker("sylvester", Config()), tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("sylvester 4x5", maker("sylvester", Config().set("m", 4).set("n", 5)),
                 tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("lyapunov n=3", maker("lyapunov", Config()), tvsolve_test::normal_state)
TVSOLVE_FD_CHECK("lyapunov n=5", maker("lyapunov", Config().set("n", 5).set("seed", 2)),
                 tvsolve_test::normal_state)

TEST_CASE("matrix equations: J v against finite differences at larger sizes", "[fd][zoo]") {
  std::mt19937_64 rng(21);
  for (const auto& [name, config] : sizes()) {
    const auto problem = make(name, config);
    INFO(problem->name());
    const Eigen::VectorXd x = tvsolve_test::normal_state(rng, *problem);
    const Eigen::VectorXd v = tvsolve_test::normal_state(rng, *problem);
    CHECK(tvsolve_test::directional_error(*problem, x, 1.7, v) < 1e-6);
  }
}

TEST_CASE("matrix equations: f(x*(t), t) = 0, and x*'s rate is its derivative and keeps f at 0",
          "[zoo][problem]") {
  for (const auto& [name, config] : sizes()) {
    const auto problem = make(name, config);
    INFO(problem->name());
    REQUIRE(problem->has_exact_solution());
    REQUIRE(problem->storage() == JacobianStorage::Sparse);
    REQUIRE(problem->rows() == problem->cols());
    for (const double t : {0.0, 0.9, 4.3, 11.0}) {
      const Eigen::VectorXd x = problem->exact_solution(t);
      const Evaluation eval = evaluated(*problem, x, t);
      CHECK(eval.f.cwiseAbs().maxCoeff() <= 1e-11 * std::max(1.0, x.cwiseAbs().maxCoeff()));
      const double h = 1e-6;
      const Eigen::VectorXd fd = (problem->exact_solution(t + h) - problem->exact_solution(t - h)) / (2 * h);
      const Eigen::VectorXd x_dot = rate(*problem, t);
      CHECK((x_dot - fd).cwiseAbs().maxCoeff() <= 1e-6 * std::max(1.0, x_dot.cwiseAbs().maxCoeff()));
      // Along x*(t): d/dt f(x*(t), t) = J ẋ* + f_t = 0.
      const Eigen::VectorXd total = eval.J_f_x_sparse * x_dot + eval.f_t;
      CHECK(total.cwiseAbs().maxCoeff() <= 1e-10 * std::max(1.0, eval.f_t.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("matrix-inverse: zhang's inverse is A^T; random's condition number is cond at every t",
          "[zoo][problem]") {
  const auto zhang = make("matrix-inverse");
  for (const double t : {0.0, 1.0, 2.5}) {
    Eigen::MatrixXd At(2, 2);  // [sin t, cos t; −cos t, sin t]ᵀ, column-major
    At << std::sin(t), -std::cos(t), std::cos(t), std::sin(t);
    CHECK((zhang->exact_solution(t) - At.reshaped()).cwiseAbs().maxCoeff() < 1e-15);
  }
  MatrixInverseOptions o;
  o.family = InverseFamily::Random;
  o.n = 6;
  o.cond = 40;
  const MatrixInverseProblem random(o);
  for (const double t : {0.0, 0.8, 7.0}) {
    const Eigen::MatrixXd A = random.A(t);
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
    CHECK(s.maxCoeff() / s.minCoeff() == Approx(40).epsilon(1e-10));
    // x* against Eigen's LU inverse, and J = I ⊗ A.
    CHECK((random.exact_solution(t) - Eigen::MatrixXd(A.inverse()).reshaped()).cwiseAbs().maxCoeff() < 1e-12);
    const Eigen::MatrixXd J = dense_J(random, t);
    Eigen::MatrixXd kron = Eigen::MatrixXd::Zero(36, 36);
    for (int b = 0; b < 6; ++b) kron.block(6 * b, 6 * b, 6, 6) = A;
    CHECK((J - kron).cwiseAbs().maxCoeff() < 1e-15);
  }
  // A moves: the rotation is not a constant.
  CHECK((random.A(0.0) - random.A(1.0)).norm() > 0.1);
}

TEST_CASE("pseudo-inverse: x* is Eigen's pseudo-inverse of A(t), for wide, square and tall A",
          "[zoo][problem]") {
  for (const auto& [m, n] : {std::pair<long, long>{2, 5}, {4, 4}, {7, 3}}) {
    PseudoInverseProblemOptions o;
    o.m = m;
    o.n = n;
    o.cond = 8;
    const PseudoInverseProblem problem(o);
    CHECK(problem.row_form() == (m <= n));
    for (const double t : {0.0, 2.2}) {
      const Eigen::MatrixXd A = problem.A(t);
      const Eigen::MatrixXd oracle = A.completeOrthogonalDecomposition().pseudoInverse();
      INFO(problem.name() << " at t = " << t);
      CHECK((problem.exact_solution(t) - oracle.reshaped()).cwiseAbs().maxCoeff() < 1e-12);
      const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
      CHECK(s.maxCoeff() / s.minCoeff() == Approx(8).epsilon(1e-10));
      // J is symmetric positive definite in both forms.
      const Eigen::MatrixXd J = dense_J(problem, t);
      CHECK((J - J.transpose()).cwiseAbs().maxCoeff() < 1e-14);
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(J).eigenvalues().minCoeff() > 0.5);
    }
  }
}

TEST_CASE("sylvester: J = I (x) A + B^T (x) I with sigma_min(J) >= 2 and ||J|| <= 6",
          "[zoo][problem]") {
  for (const auto& [m, n] : {std::pair<long, long>{3, 2}, {1, 4}, {5, 5}}) {
    SylvesterOptions o;
    o.m = m;
    o.n = n;
    const SylvesterProblem problem(o);
    for (const double t : {0.0, 1.3, 6.0}) {
      const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(dense_J(problem, t)).singularValues();
      INFO(problem.name() << " at t = " << t);
      CHECK(s.minCoeff() >= 2.0);
      CHECK(s.maxCoeff() <= 6.0);
    }
  }
}

TEST_CASE("lyapunov: A stable, Q positive definite, X* symmetric positive definite, and the "
          "residual of the dense equation is zero", "[zoo][problem]") {
  for (const long n : {1L, 3L, 8L}) {
    LyapunovOptions o;
    o.n = n;
    o.seed = static_cast<std::uint64_t>(n);
    const LyapunovProblem problem(o);
    for (const double t : {0.0, 0.6, 9.0}) {
      INFO(problem.name() << " at t = " << t);
      const Eigen::MatrixXd A = problem.A(t), Q = problem.Q(t);
      CHECK(Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().real().maxCoeff() < -1.5);
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues().minCoeff() >= 1.0);
      const Eigen::MatrixXd X = problem.unpack(problem.exact_solution(t));
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(X).eigenvalues().minCoeff() >= 1.0 - 1e-12);
      CHECK((A.transpose() * X + X * A + Q).cwiseAbs().maxCoeff() < 1e-12);
      // f at any symmetric X is the lower triangle of Aᵀ X + X A + Q.
      std::mt19937_64 rng(static_cast<std::uint64_t>(n));
      const Eigen::VectorXd y = tvsolve_test::normal_state(rng, problem);
      const Eigen::MatrixXd Y = problem.unpack(y);
      CHECK((evaluated(problem, y, t).f - problem.pack(A.transpose() * Y + Y * A + Q)).cwiseAbs().maxCoeff() <
            1e-12);
    }
  }
}

TEST_CASE("matrix equations: bad settings are refused in one line naming them", "[zoo][bad-input]") {
  CHECK_THROWS_WITH(make("matrix-inverse", Config().set("n", 5)),
                    Catch::Contains("n is a setting of family=random"));
  CHECK_THROWS_WITH(make("matrix-inverse", Config().set("family", "hilbert")), Catch::Contains("family"));
  CHECK_THROWS_WITH(make("matrix-inverse", Config().set("family", "random").set("cond", 0.5)),
                    Catch::Contains("cond"));
  CHECK_THROWS_WITH(make("matrix-inverse", Config().set("family", "random").set("n", 2000)),
                    Catch::Contains("would need about") || Catch::Contains("int index"));
  CHECK_THROWS_WITH(make("pseudo-inverse", Config().set("m", 0)), Catch::Contains("m"));
  CHECK_THROWS_WITH(make("sylvester", Config().set("k", 2)), Catch::Contains("k"));
  CHECK_THROWS_WITH(make("lyapunov", Config().set("n", 100000)), Catch::Contains("would need about"));
  SylvesterOptions bad;
  bad.m = -1;
  CHECK_THROWS_WITH(SylvesterProblem(bad), Catch::Contains("m"));
}

// The order study on the inverse and Sylvester problems: MNI (which feeds f_t forward)
// has MSSRE = O(Δ²), as on the seeds' systems (test_properties_order.cpp).
TEST_CASE("order study: MNI is O(dt^2) on matrix-inverse and sylvester", "[zoo][property][order]") {
  using namespace tvsolve_properties;
  const std::vector<double> ladder = geometric_ladder(0.04, 0.5, 5);
  for (const auto& [name, config] :
       {std::pair<std::string, Config>{"matrix-inverse", Config().set("family", "random").set("n", 2)},
        {"matrix-inverse", Config().set("family", "random").set("n", 5).set("cond", 5)},
        {"sylvester", Config()},
        {"sylvester", Config().set("m", 2).set("n", 4).set("seed", 3)}}) {
    const auto problem = make(name, config);
    const auto points = sweep_sampling_period(builtin_plugins(), *problem, study(mni(), 0.01, 6.0), ladder);
    const LogLogFit fit = fit_points(points);
    INFO(problem->name() << ": slope " << fit.slope << ", residual " << fit.residual);
    CHECK(fit.points == static_cast<int>(ladder.size()));
    CHECK(std::abs(fit.slope - 2.0) <= 0.2);
  }
}

// On zhang's A(t), a rotation at constant speed with X* = Aᵀ, MNI's Δ² constant
// ‖Ṗẋ* + Pẍ*‖ = ‖Ȧ Ẋ* + A Ẍ*‖ is exactly 0 (docs/zoo.md): MNI tracks it to round-off at
// any Δ, while ZNN's Δ²‖Pẍ*‖/(2η) = Δ²/(2η) (‖Ẍ*‖₂ = ‖A‖₂ = 1, vec's 2-norm: √2) does not vanish.
TEST_CASE("order study: on zhang's inverse MNI's leading term vanishes, ZNN's does not",
          "[zoo][property][order]") {
  using namespace tvsolve_properties;
  const auto problem = make("matrix-inverse");
  const double dt = 0.01;
  const Summary m = run_steady_state(builtin_plugins(), *problem, study(mni(), dt, 6.0));
  const Summary z = run_steady_state(builtin_plugins(), *problem, study(znn(0.25), dt, 6.0));
  INFO("mni " << m.mssre << ", znn " << z.mssre);
  CHECK(m.mssre < 1e-12);
  CHECK(z.mssre == Approx(std::sqrt(2.0) * dt * dt / (2 * 0.25)).epsilon(0.02));
}

#ifdef TVSOLVE_HAVE_SUITESPARSE
TEST_CASE("matrix-inverse random runs on cholmod and tracks A^-1", "[zoo][sparse]") {
  const auto problem = make("matrix-inverse", Config().set("family", "random").set("n", 20));
  tvsolve_properties::Rule rule = tvsolve_properties::mni();
  StudyCase c = tvsolve_properties::study(rule, 0.01, 1.0);
  c.backend = "cholmod";
  const Summary s = run_steady_state(builtin_plugins(), *problem, c);
  CHECK(s.status == RunStatus::Completed);
  CHECK(s.mssre < 1e-2);
}
#endif

TEST_CASE("tvsolve list shows the matrix equations, and run tracks zhang's A^T(t)", "[zoo][cli]") {
  const auto list = tvsolve_test::run_cli("list");
  REQUIRE(list.code == 0);
  for (const char* name : {"matrix-inverse", "pseudo-inverse", "sylvester", "lyapunov"})
    CHECK_THAT(list.text, Catch::Contains(name));
  const std::string trace = "zoo_zhang_trace.csv";
  const auto out = tvsolve_test::run_cli(
      "run --problem matrix-inverse --set family=zhang --stepper mni --dt 0.001 --tf 10 "
      "--trace-state --trace " + trace);
  REQUIRE(out.code == 0);
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  CHECK(line == "k,t,residual,iterations,x0,x1,x2,x3");
  double worst = 0.0;
  long rows = 0;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(fields, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 8);
    ++rows;
    const double t = v[1];
    if (t < 1.0) continue;  // past the start from X = 0
    const double At[4] = {std::sin(t), std::cos(t), -std::cos(t), std::sin(t)};  // vec(Aᵀ)
    for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(v[4 + i] - At[i]));
  }
  std::remove(trace.c_str());
  CHECK(rows == 10000);  // t in [0, 10)
  CHECK(worst < 1e-4);
}
