// Autodiff problems (include/tvsolve/autodiff.hpp) against the analytic
// Jacobians and time derivatives of the built-in problems — the m x n paper
// system, two serial chains tracking their paths, the Stewart leg lengths —
// to 1e-12 at random points; and what a functor that fails does to a run.
#include "autodiff_functors.hpp"
#include "fd_check.hpp"

#include "tvsolve/autodiff.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/simulate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <thread>

namespace {

using tvsolve::EvalRequest;
using tvsolve::Evaluation;
using tvsolve::Problem;
using namespace tvsolve_test;

struct Differences {
  double f = 0.0, jacobian = 0.0, time_derivative = 0.0;
};

// Largest |autodiff − analytic| of f, J_f_x and f_t at (x, t), each relative to
// max(1, |analytic entries|).
Differences compare(const Problem& autodiff, const Problem& analytic, const Eigen::VectorXd& x,
                    double t) {
  Evaluation a, b;
  tvsolve::prepare_evaluation(autodiff, a);
  tvsolve::prepare_evaluation(analytic, b);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  autodiff.evaluate(x, t, all, a);
  analytic.evaluate(x, t, all, b);
  REQUIRE_FALSE(a.failed);
  auto relative = [](const auto& ours, const auto& theirs) {
    return (ours - theirs).cwiseAbs().maxCoeff() / std::max(1.0, theirs.cwiseAbs().maxCoeff());
  };
  return {relative(a.f, b.f), relative(a.J_f_x, b.J_f_x), relative(a.f_t, b.f_t)};
}

// 50 random points, x from `state`, t uniform in [t_lo, t_hi).
template <class State>
void check_against(const Problem& autodiff, const Problem& analytic, State state, double t_lo,
                   double t_hi) {
  REQUIRE(autodiff.rows() == analytic.rows());
  REQUIRE(autodiff.cols() == analytic.cols());
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> time(t_lo, t_hi);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd x = state(rng);
    const double t = time(rng);
    const Differences d = compare(autodiff, analytic, x, t);
    INFO("trial " << trial << " at t = " << t);
    CHECK(d.f < 1e-12);
    CHECK(d.jacobian < 1e-12);
    CHECK(d.time_derivative < 1e-12);
  }
}

auto normal_states(int n, double scale = 1.0) {
  return [n, scale](std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, scale);
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) x[i] = normal(rng);
    return x;
  };
}

// N: the arm's joints, for the fixed-size form.
template <class Curve, int N>
void check_arm(const std::string& name) {
  const auto analytic = tvsolve::builtin_plugins().problem(name);
  const auto& tracking = dynamic_cast<const tvsolve::PositionTrackingProblem&>(*analytic);
  const auto& path = dynamic_cast<const tvsolve::CurvePath&>(tracking.path());
  const Tracking<Curve> functor{tracking.chain(), path, Curve{}};
  REQUIRE(tracking.cols() == N);
  const auto fixed = tvsolve::autodiff_problem<3, N>(name, functor);
  const auto dynamic = tvsolve::autodiff_problem(name, 3, N, functor);
  const Eigen::VectorXd home = tracking.default_initial_state();
  auto near_home = [home](std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 0.5);
    Eigen::VectorXd q = home;
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += normal(rng);
    return q;
  };
  const double T = path.timing().duration;
  check_against(*dynamic, *analytic, near_home, 0.02 * T, 0.98 * T);
  check_against(*fixed, *analytic, near_home, 0.02 * T, 0.98 * T);
}

// An equation that stops being computable after t = 1.
struct FailsLater {
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN: returns NaN; 0: returns false
  template <class T>
  bool operator()(const T* x, const T& t, T* f) const {
    using std::sin;
    f[0] = x[0] - sin(t);
    f[1] = x[1] + x[0] * x[0];
    if (t > 1.0) {
      if (!std::isnan(value)) return false;
      f[1] = f[1] * value;
    }
    return true;
  }
};

// Writes f[1] only before t = 0.5; returns void (it always succeeds).
struct Forgets {
  template <class T>
  void operator()(const T* x, const T& t, T* f) const {
    f[0] = x[0] - t;
    if (t < 0.5) f[1] = x[1];
  }
};

tvsolve::Summary run(const Problem& problem, const std::string& stepper, double tf = 2.0) {
  const auto s = tvsolve::builtin_plugins().stepper(stepper);
  const auto noise = tvsolve::make_zero_disturbance();
  tvsolve::SimulateOptions options;
  options.tf = tf;
  return tvsolve::simulate(problem, *s, *noise, problem.default_initial_state(), options).summary;
}

}  // namespace

TEST_CASE("autodiff: the paper's m x n system, sizes at run time and fixed", "[autodiff]") {
  for (auto [m, n] : {std::pair{10, 11}, std::pair{3, 5}, std::pair{7, 4}, std::pair{1, 1}}) {
    INFO(m << " x " << n);
    const tvsolve::PaperLinearSystem analytic(m, n);
    const auto dynamic = tvsolve::autodiff_problem("paper", m, n, PaperLinear{m, n});
    check_against(*dynamic, analytic, normal_states(n), 0.0, 10.0);
  }
  const tvsolve::PaperLinearSystem analytic(10, 11);
  const auto fixed = tvsolve::autodiff_problem<10, 11>("paper", PaperLinear{10, 11});
  check_against(*fixed, analytic, normal_states(11), 0.0, 10.0);
  const auto one_pass = std::make_unique<tvsolve::AutoDiffProblem<PaperLinear, 10, 11, 12>>(
      "paper", 10, 11, PaperLinear{10, 11});
  check_against(*one_pass, analytic, normal_states(11), 0.0, 10.0);
  // Every stride gives the same numbers: the passes only split the dual components.
  const auto one = std::make_unique<tvsolve::AutoDiffProblem<PaperLinear, -1, -1, 1>>(
      "paper", 10, 11, PaperLinear{10, 11});
  const auto wide = std::make_unique<tvsolve::AutoDiffProblem<PaperLinear, -1, -1, 16>>(
      "paper", 10, 11, PaperLinear{10, 11});
  check_against(*one, analytic, normal_states(11), 0.0, 10.0);
  check_against(*wide, analytic, normal_states(11), 0.0, 10.0);
}

TEST_CASE("autodiff: serial chains tracking their paths (PUMA 560, Panda)", "[autodiff][robots]") {
  check_arm<Tricuspid, 6>("puma560-tricuspid");
  check_arm<Clover, 7>("panda-clover");
}

TEST_CASE("autodiff: the Stewart leg lengths over the full pose", "[autodiff][robots]") {
  const Eigen::Matrix<double, 6, 1> b = platform().leg_lengths(platform().home());
  const AimedLegs analytic(b);
  const auto autodiff = tvsolve::autodiff_problem<6, 6>("legs", LegLengths{b});
  auto near_home = [](std::mt19937_64& rng) {
    std::uniform_real_distribution<double> offset(-0.03, 0.03), angle(-0.3, 0.3);
    Eigen::VectorXd x(6);
    x.head<3>() =
        platform().home().position + Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    for (int i = 3; i < 6; ++i) x[i] = angle(rng);
    return x;
  };
  check_against(*autodiff, analytic, near_home, 0.0, 1.0);
}

TEST_CASE("autodiff: each request fills what it asks for", "[autodiff]") {
  const auto problem = tvsolve::autodiff_problem("paper", 4, 6, PaperLinear{4, 6});
  const tvsolve::PaperLinearSystem analytic(4, 6);
  Evaluation full, part;
  tvsolve::prepare_evaluation(*problem, part);
  tvsolve::prepare_evaluation(analytic, full);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(6, -1.0, 2.0);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  analytic.evaluate(x, 0.7, all, full);
  const double poison = -12345.0;  // left alone where not asked for

  part.J_f_x.setConstant(poison);
  part.f_t.setConstant(poison);
  problem->evaluate(x, 0.7, EvalRequest{}, part);  // f only
  CHECK((part.f - full.f).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((part.J_f_x.array() == poison).all());
  CHECK((part.f_t.array() == poison).all());

  EvalRequest jacobian_only;
  jacobian_only.jacobian = true;
  problem->evaluate(x, 0.7, jacobian_only, part);
  CHECK((part.J_f_x - full.J_f_x).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((part.f_t.array() == poison).all());

  EvalRequest time_only;
  time_only.time_derivative = true;
  part.J_f_x.setConstant(poison);
  part.f.setZero();
  problem->evaluate(x, 0.7, time_only, part);
  CHECK((part.f - full.f).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((part.f_t - full.f_t).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((part.J_f_x.array() == poison).all());
}

TEST_CASE("autodiff: runs share one problem across threads", "[autodiff][parallel]") {
  const auto problem = tvsolve::autodiff_problem("paper", 10, 11, PaperLinear{10, 11});
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  auto evaluate_many = [&](Eigen::MatrixXd& out) {
    Evaluation eval;
    tvsolve::prepare_evaluation(*problem, eval);
    out.setZero(11, 200);
    for (int k = 0; k < 200; ++k) {
      problem->evaluate(Eigen::VectorXd::Constant(11, 0.01 * k), 0.05 * k, all, eval);
      out.col(k) =
          eval.J_f_x.row(k % 10).transpose() + eval.f_t[k % 10] * Eigen::VectorXd::Ones(11);
    }
  };
  Eigen::MatrixXd serial, first, second;
  evaluate_many(serial);
  std::thread a([&] { evaluate_many(first); }), b([&] { evaluate_many(second); });
  a.join();
  b.join();
  CHECK(first == serial);
  CHECK(second == serial);
}

TVSOLVE_FD_CHECK("autodiff paper system 3x5",
                 [] { return tvsolve::autodiff_problem("paper", 3, 5, PaperLinear{3, 5}); },
                 tvsolve_test::normal_state)

TEST_CASE("autodiff: sizes that do not fit are refused", "[autodiff][bad-input]") {
  using Fixed = tvsolve::AutoDiffProblem<PaperLinear, 3, 5>;
  CHECK_THROWS_WITH(Fixed("p", 4, 5, PaperLinear{4, 5}),
                    Catch::Contains("4 x 5 does not fit its sizes 3 x 5"));
  CHECK_THROWS_WITH(tvsolve::autodiff_problem("p", 0, 5, PaperLinear{0, 5}),
                    Catch::Contains("0 x 5 does not fit"));
  CHECK_THROWS_WITH(tvsolve::autodiff_problem("p", 3, 5, PaperLinear{3, 5}, Eigen::VectorXd(2)),
                    Catch::Contains("x0 has 2 entries, the problem has 5 unknowns"));
}

TEST_CASE("autodiff: a functor that returns false or NaN stops the run with its status",
          "[autodiff][bad-input]") {
  const auto nan = tvsolve::autodiff_problem<2, 2>("fails-later", FailsLater{});
  const auto refuses = tvsolve::autodiff_problem<2, 2>("fails-later", FailsLater{0.0});
  for (const char* stepper : {"mni", "znn", "ceres"}) {
    INFO(stepper);
    const tvsolve::Summary a = run(*nan, stepper);
    CHECK(a.status == tvsolve::RunStatus::NonFinite);
    CHECK(a.samples > 100);  // what came before t = 1 is kept
    CHECK(a.samples < 110);
    const tvsolve::Summary b = run(*refuses, stepper);
    CHECK(b.status == tvsolve::RunStatus::EvaluationFailed);
    CHECK_THAT(b.message, Catch::Contains("fails-later: the residual functor returned false"));
    CHECK(b.samples > 100);
  }
}

TEST_CASE("autodiff: a residual the functor leaves unwritten is NaN, not stale", "[autodiff]") {
  const auto problem = tvsolve::autodiff_problem<2, 2>("forgets", Forgets{});
  const tvsolve::Summary s = run(*problem, "nri");
  CHECK(s.status == tvsolve::RunStatus::NonFinite);
  CHECK(s.samples == 51);  // t = 0.5 is the first sample with f[1] unwritten
}
