// The `ceres` solve-to-convergence stepper (include/tvsolve/solvers/ceres.hpp):
// each step solves the sample's equation f(x, t_k) + d_k = 0 (in least
// squares) to its tolerances, on dense and sparse problems alike, at position
// and velocity level, and says why when it cannot.
#include "cli_runner.hpp"
#include "fd_check.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/problems/velocity_tracking.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/solvers/ceres.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace {

using tvsolve::CeresStepper;
using tvsolve::CeresStepperOptions;
using tvsolve::EvalRequest;
using tvsolve::Evaluation;
using tvsolve::Problem;

// ‖f(x, t) + d‖ of `problem` at x.
double equation_residual(const Problem& problem, const Eigen::VectorXd& x, double t,
                         const Eigen::VectorXd& d) {
  Evaluation eval;
  tvsolve::prepare_evaluation(problem, eval);
  problem.evaluate(x, t, EvalRequest{}, eval);
  return (eval.f + d).norm();
}

// A nonlinear tridiagonal system, f_i = x_i³ + 2x_i − x_{i−1} − x_{i+1} − sin(t + i/n):
// its Jacobian diag(3x_i² + 2) − the off-diagonals is diagonally dominant, so the
// solution of each sample is unique. Stored sparse, or (the twin) dense.
class Tridiagonal final : public Problem {
 public:
  Tridiagonal(int n, tvsolve::JacobianStorage storage, bool drifting_pattern = false)
      : n_(n), storage_(storage), drifting_(drifting_pattern) {}
  std::string name() const override { return "tridiagonal"; }
  int rows() const override { return n_; }
  int cols() const override { return n_; }
  tvsolve::JacobianStorage storage() const override { return storage_; }
  Eigen::SparseMatrix<double> jacobian_pattern() const override { return pattern(false); }

  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    for (int i = 0; i < n_; ++i) {
      const double left = i > 0 ? x[i - 1] : 0.0, right = i + 1 < n_ ? x[i + 1] : 0.0;
      out.f[i] = x[i] * x[i] * x[i] + 2.0 * x[i] - left - right - std::sin(t + double(i) / n_);
      if (request.time_derivative) out.f_t[i] = -std::cos(t + double(i) / n_);
    }
    if (!request.jacobian) return;
    if (storage_ == tvsolve::JacobianStorage::Dense) {
      out.J_f_x.setZero();
      for (int i = 0; i < n_; ++i) {
        out.J_f_x(i, i) = 3.0 * x[i] * x[i] + 2.0;
        if (i > 0) out.J_f_x(i, i - 1) = -1.0;
        if (i + 1 < n_) out.J_f_x(i, i + 1) = -1.0;
      }
      return;
    }
    // After t = 1 the drifting variant announces one pattern and fills another.
    out.J_f_x_sparse = pattern(drifting_ && t > 1.0);
    for (int i = 0; i < n_; ++i) out.J_f_x_sparse.coeffRef(i, i) = 3.0 * x[i] * x[i] + 2.0;
  }

 private:
  Eigen::SparseMatrix<double> pattern(bool extra) const {
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < n_; ++i) {
      entries.emplace_back(i, i, 2.0);
      if (i > 0) entries.emplace_back(i, i - 1, -1.0);
      if (i + 1 < n_) entries.emplace_back(i, i + 1, -1.0);
    }
    if (extra) entries.emplace_back(0, n_ - 1, 0.0);
    Eigen::SparseMatrix<double> J(n_, n_);
    J.setFromTriplets(entries.begin(), entries.end());
    J.makeCompressed();
    return J;
  }
  int n_;
  tvsolve::JacobianStorage storage_;
  bool drifting_;
};

std::unique_ptr<tvsolve::Stepper> ceres_stepper(const tvsolve::Config& settings = {}) {
  return tvsolve::builtin_plugins().stepper("ceres", settings);
}

tvsolve::SimulateOptions span(double tf, double dt = 0.01) {
  tvsolve::SimulateOptions options;
  options.tf = tf;
  options.dt = dt;
  return options;
}

}  // namespace

TVSOLVE_FD_CHECK("tridiagonal test system (sparse)",
                 [] { return std::make_unique<Tridiagonal>(6, tvsolve::JacobianStorage::Sparse); },
                 tvsolve_test::normal_state)

TEST_CASE("ceres: each step solves the sample's equation, noise included", "[ceres]") {
  // Square (10 x 10): the sample's solution is unique, the exact one.
  const tvsolve::PaperLinearSystem problem(10, 10);
  CeresStepper stepper;
  stepper.reset(problem, problem.exact_solution(0.0));
  CHECK(stepper.backend_name() == "ceres-dense-qr");
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(10);
  for (int k = 0; k < 20; ++k) {
    const double t = 0.05 * k;
    const auto report = stepper.step(t, 0.05, none);
    REQUIRE(report.updated);
    CHECK(report.solve.iterations >= (k == 0 ? 0 : 1));  // it starts at the solution of t = 0
    CHECK((stepper.x() - problem.exact_solution(t)).norm() < 1e-9);
  }
  // Under a disturbance term it solves f + d_k = 0: it follows the noisy equation.
  const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(10, -0.3, 0.4);
  REQUIRE(stepper.step(1.0, 0.05, d).updated);
  CHECK(equation_residual(problem, stepper.x(), 1.0, d) < 1e-10);
  CHECK(equation_residual(problem, stepper.x(), 1.0, none) > 0.5 * d.norm());
}

TEST_CASE("ceres: identity damping keeps an underdetermined sample's correction minimum-norm",
          "[ceres]") {
  // On a linear problem one NRI step is the minimum-norm solve of the sample's
  // equation: the converged ceres step must be the same point.
  const tvsolve::PaperLinearSystem problem(10, 11);
  const auto nri = tvsolve::builtin_plugins().stepper("nri");
  const auto identity = ceres_stepper();
  const auto scaled = ceres_stepper(tvsolve::Config().set("scaling", "jacobi"));
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(11, -1.0, 1.0);
  const Eigen::VectorXd d = Eigen::VectorXd::Constant(10, 0.02);
  for (auto* s : {nri.get(), identity.get(), scaled.get()}) s->reset(problem, x0);
  CHECK(scaled->backend_name() == "ceres-jacobi-dense-qr");
  double drift = 0.0;
  for (int k = 0; k < 50; ++k) {
    for (auto* s : {nri.get(), identity.get(), scaled.get()})
      REQUIRE(s->step(0.02 * k, 0.02, d).updated);
    CHECK((identity->x() - nri->x()).norm() < 1e-9 * (1.0 + nri->x().norm()));
    drift = std::max(drift, (scaled->x() - nri->x()).norm());
  }
  CHECK(drift > 1e-3);  // Ceres' default scaling leaves the minimum-norm path
}

TEST_CASE("ceres: on a nonlinear arm it converges where one Newton step does not", "[ceres]") {
  const auto problem = tvsolve::builtin_plugins().problem("puma560-tricuspid");
  const Eigen::VectorXd d = Eigen::Vector3d(0.02, -0.01, 0.015);  // a 2.7 cm disturbance
  for (const char* rule : {"ceres", "nri"}) {
    const auto stepper = tvsolve::builtin_plugins().stepper(rule);
    stepper->reset(*problem, problem->default_initial_state());
    REQUIRE(stepper->step(2.5, 0.01, d).updated);
    const double left = equation_residual(*problem, stepper->x(), 2.5, d);
    INFO(rule << " leaves " << left);
    if (std::string(rule) == "ceres") CHECK(left < 1e-10);
    else CHECK(left > 1e-6);  // the Newton step's quadratic remainder
  }
}

TEST_CASE("ceres: a run reports its iterations, per sample and in the summary", "[ceres]") {
  const auto problem = tvsolve::builtin_plugins().problem("puma560-tricuspid");
  const auto stepper = ceres_stepper();
  const auto noise = tvsolve::make_zero_disturbance();
  const tvsolve::Result result =
      tvsolve::simulate(*problem, *stepper, *noise, problem->default_initial_state(), span(1.0));
  REQUIRE(result.summary.status == tvsolve::RunStatus::Completed);
  CHECK(result.summary.backend == "ceres-dense-qr");
  long sum = 0;
  for (const auto& s : result.trace) sum += s.iterations;
  CHECK(sum == result.summary.solver_iterations);
  CHECK(result.summary.solver_iterations >= result.summary.steps);  // at least one per update
  // Noise-free, what is left is the lag of one sample: ‖r_d(t_{k+1}) − r_d(t_k)‖ ≤ Δ·max‖ṙ_d‖.
  const auto& path = dynamic_cast<const tvsolve::PositionTrackingProblem&>(*problem).path();
  double lag = 0.0;
  for (int k = 0; k < 100; ++k)
    lag = std::max(lag, (path.position(0.01 * (k + 1)) - path.position(0.01 * k)).norm());
  CHECK(result.summary.mssre < lag * (1.0 + 1e-6));
  CHECK(result.summary.mssre > lag * 0.5);
}

TEST_CASE("ceres: sparse problems are solved on their pattern (sparse normal Cholesky)",
          "[ceres][sparse]") {
  const Tridiagonal sparse(40, tvsolve::JacobianStorage::Sparse);
  const Tridiagonal dense(40, tvsolve::JacobianStorage::Dense);
  const auto a = ceres_stepper(), b = ceres_stepper();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(40), none = Eigen::VectorXd::Zero(40);
  a->reset(sparse, x0);
  b->reset(dense, x0);
  CHECK(a->backend_name() == "ceres-sparse-normal-cholesky");
  CHECK(b->backend_name() == "ceres-dense-qr");
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    REQUIRE(a->step(t, 0.1, none).updated);
    REQUIRE(b->step(t, 0.1, none).updated);
    CHECK(equation_residual(sparse, a->x(), t, none) < 1e-10);
    CHECK((a->x() - b->x()).norm() < 1e-9 * (1.0 + b->x().norm()));
  }
}

TEST_CASE("ceres: what it cannot do, it says before or at the sample", "[ceres][bad-input]") {
  SECTION("invalid options") {
    CHECK_THROWS_WITH(ceres_stepper(tvsolve::Config().set("max_num_iterations", "0")),
                      Catch::Contains("max_num_iterations = 0 is outside [1, "));
    CHECK_THROWS_WITH(ceres_stepper(tvsolve::Config().set("linear_solver", "cgnr")),
                      Catch::Contains("linear_solver"));
    CHECK_THROWS_WITH(ceres_stepper(tvsolve::Config().set("function_tolerance", "1")),
                      Catch::Contains("function_tolerance"));
    CeresStepperOptions bad;
    bad.gradient_tolerance = -1.0;
    CHECK_THROWS_WITH(CeresStepper(bad),
                      Catch::Contains("gradient_tolerance = -1 must lie in [0, 1)"));
  }
  SECTION("a dense solver on a large sparse problem") {
    const Tridiagonal big(6000, tvsolve::JacobianStorage::Sparse);
    const auto stepper = ceres_stepper(tvsolve::Config().set("linear_solver", "dense-qr"));
    CHECK_THROWS_WITH(stepper->reset(big, Eigen::VectorXd::Zero(6000)),
                      Catch::Contains("use sparse-normal-cholesky"));
  }
  SECTION("a sparse pattern that changes stops the run") {
    const Tridiagonal drifting(8, tvsolve::JacobianStorage::Sparse, /*drifting_pattern=*/true);
    const auto stepper = ceres_stepper();
    const auto noise = tvsolve::make_zero_disturbance();
    const tvsolve::Summary s =
        tvsolve::simulate(drifting, *stepper, *noise, Eigen::VectorXd::Zero(8), span(2.0)).summary;
    CHECK(s.status == tvsolve::RunStatus::NonFinite);
    CHECK_THAT(s.message, Catch::Contains("pattern differs from the one announced"));
    CHECK(s.samples == 102);  // t = 1.01 is the first sample past t = 1
  }
  SECTION("too few iterations: not converged, x stays x_k") {
    const auto problem = tvsolve::builtin_plugins().problem("puma560-tricuspid");
    const auto stepper = ceres_stepper(tvsolve::Config().set("max_num_iterations", "1"));
    stepper->reset(*problem, problem->default_initial_state());
    const auto report = stepper->step(2.5, 0.01, Eigen::Vector3d(0.05, 0.0, 0.0));
    CHECK_FALSE(report.updated);
    CHECK(report.status == tvsolve::FactorStatus::NotConverged);
    CHECK_THAT(report.message, Catch::Contains("did not converge in 1 iterations"));
    CHECK(stepper->x() == problem->default_initial_state());
  }
  SECTION("a step before reset, or after a reset that threw") {
    const tvsolve::PaperLinearSystem p(3, 3);
    CeresStepper stepper;
    CHECK_THROWS_AS(stepper.step(0.0, 0.01, Eigen::VectorXd::Zero(3)), std::logic_error);
    stepper.reset(p, Eigen::VectorXd::Zero(3));
    CHECK(&stepper.problem() == &p);
    CHECK(stepper.step(0.0, 0.01, Eigen::VectorXd::Zero(3)).updated);
    CHECK_THROWS_AS(stepper.reset(p, Eigen::VectorXd::Zero(4)), std::invalid_argument);
    CHECK_THROWS_AS(stepper.step(0.0, 0.01, Eigen::VectorXd::Zero(3)), std::logic_error);
    CHECK_THROWS_AS(stepper.residual_norm(0.0), std::logic_error);
  }
}

TEST_CASE("ceres: save and restore continue a run bit for bit", "[ceres]") {
  const tvsolve::PaperLinearSystem problem(10, 11);
  CeresStepper stepper;
  stepper.reset(problem, Eigen::VectorXd::Zero(11));
  const Eigen::VectorXd d = Eigen::VectorXd::Constant(10, 0.01);
  for (int k = 0; k < 5; ++k) stepper.step(0.01 * k, 0.01, d);
  const tvsolve::StepperState saved = stepper.save();
  CHECK(saved.stepper == "ceres");
  CHECK(saved.steps == 5);
  auto continue_run = [&] {
    for (int k = 5; k < 10; ++k) stepper.step(0.01 * k, 0.01, d);
    return Eigen::VectorXd(stepper.x());
  };
  const Eigen::VectorXd first = continue_run();
  stepper.restore(saved);
  CHECK(stepper.steps() == 5);
  CHECK(continue_run() == first);
  tvsolve::StepperState foreign = saved;
  foreign.stepper = "mni";
  CHECK_THROWS_WITH(stepper.restore(foreign), Catch::Contains("cannot restore a 'mni' state"));
}

TEST_CASE("ceres: runs at velocity level as every stepper does", "[ceres][robots]") {
  const auto problem = tvsolve::builtin_plugins().problem("puma560-tricuspid");
  const auto& arm = dynamic_cast<const tvsolve::PositionTrackingProblem&>(*problem);
  const auto noise = tvsolve::make_zero_disturbance();
  auto velocity_run = [&](const char* rule) {
    tvsolve::VelocityLevel level(arm);
    const auto stepper = tvsolve::builtin_plugins().stepper(rule);
    return tvsolve::simulate(level, *stepper, *noise, arm.default_initial_state(), span(2.0))
        .summary;
  };
  const tvsolve::Summary ceres = velocity_run("ceres"), nri = velocity_run("nri");
  REQUIRE(ceres.status == tvsolve::RunStatus::Completed);
  // Both solve J θ̇ = ṙ_d exactly at each sample; the joints integrate the same lag.
  CHECK(ceres.mssre == Approx(nri.mssre).epsilon(0.05));
}

TEST_CASE("ceres: from the command line", "[ceres][cli]") {
  using tvsolve_test::run_cli;
  const auto list = run_cli("list");
  CHECK_THAT(list.text, Catch::Contains("ceres — solve-to-convergence baseline") &&
                            Catch::Contains("linear_solver (choice: auto | dense-qr"));
  const auto paper = run_cli("run --problem paper-linear --stepper ceres --dt 0.01 --tf 1");
  CHECK(paper.code == 0);
  CHECK_THAT(paper.text, Catch::Contains("stepper ceres (backend ceres-dense-qr)"));
  const auto arm = run_cli("run --problem puma560-tricuspid --stepper ceres --tf 1 "
                           "--trust_region dogleg --max_num_iterations 20");
  CHECK(arm.code == 0);
  CHECK_THAT(arm.text, Catch::Contains("backend ceres-dogleg-dense-qr"));
  const auto bad = run_cli("run --stepper ceres --parameter_tolerance 2");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text, Catch::Contains("parameter_tolerance = 2 is outside [0, 1)"));
}
