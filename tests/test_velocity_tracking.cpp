// Seed 000's velocity-level tracking (velocity_tracking.hpp): the velocity
// equation's f, J and f_t, and the one-step identity θ_1 = θ_0 + Δ θ̇_1 with θ̇_1 from the
// stepper's own rule.
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/velocity_tracking.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tvsolve;

namespace {

// PUMA on the tricuspid with the linear timing, so that ṙ_d(0) ≠ 0 and r̈_d ≠ 0.
std::unique_ptr<Problem> moving_puma() {
  return builtin_plugins().problem("puma560-tricuspid", Config().set("timing", "linear"));
}

Eigen::MatrixXd jacobian_at(const SerialChain& chain, const Eigen::VectorXd& q) {
  ChainWorkspace ws(chain);
  forward_kinematics(chain, q, ws);
  Eigen::MatrixXd J(3, chain.dof());
  position_jacobian(chain, ws, J);
  return J;
}

Eigen::MatrixXd pinv(const Eigen::MatrixXd& J) {
  return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).pseudoInverse();
}

}  // namespace

TEST_CASE("velocity level: the equation is J(θ) θ̇ = ṙ_d(t) with its rates", "[velocity]") {
  const auto owner = moving_puma();
  const auto& problem = dynamic_cast<const PositionTrackingProblem&>(*owner);
  const SerialChain& chain = problem.chain();
  Eigen::VectorXd theta = problem.default_initial_state();
  theta += Eigen::VectorXd::LinSpaced(6, -0.2, 0.3);
  const Eigen::VectorXd theta_dot = Eigen::VectorXd::LinSpaced(6, 0.7, -0.4);
  const double t = 1.3;

  const VelocityEquation equation(problem);
  Evaluation eval;
  prepare_evaluation(equation, eval);
  equation.set_joint_angles(*eval.workspace, theta);
  EvalRequest all;
  all.jacobian = all.time_derivative = true;
  equation.evaluate(theta_dot, t, all, eval);

  const Eigen::MatrixXd J = jacobian_at(chain, theta);
  CHECK((eval.J_f_x - J).norm() < 1e-15);
  CHECK((eval.f - (J * theta_dot - problem.path().velocity(t))).norm() < 1e-14);
  // J̇ θ̇ − r̈_d against differences with another step (both O(h²) accurate).
  const double h = 1e-4;
  const Eigen::MatrixXd J_dot =
      (jacobian_at(chain, theta + h * theta_dot) - jacobian_at(chain, theta - h * theta_dot)) /
      (2 * h);
  const Eigen::Vector3d r_ddot =
      (problem.path().velocity(t + h) - problem.path().velocity(t - h)) / (2 * h);
  const Eigen::Vector3d f_t = J_dot * theta_dot - r_ddot;
  CHECK((eval.f_t - f_t).norm() < 1e-6 * f_t.norm());
  CHECK(r_ddot.norm() > 0.01);

  // θ_k is the workspace's: two workspaces, two sets of angles, one equation.
  Evaluation other;
  prepare_evaluation(equation, other);
  equation.set_joint_angles(*other.workspace, problem.default_initial_state());
  equation.evaluate(theta_dot, t, EvalRequest{}, other);
  CHECK((other.f - eval.f).norm() > 1e-3);
  CHECK_THROWS_AS(VelocityEquation(problem, 0.0), std::invalid_argument);
}

TEST_CASE("velocity level: one MNI step is θ_1 = θ_0 + Δ J⁺((1 + ϑ) ṙ_d(0) − Δω)", "[velocity]") {
  // From rest (θ̇_0 = 0): e_0 = −ṙ_d(0), and MNI's θ̇_1 = θ̇_0 − J⁺(e_0 + ϑ e_0 + Δω).
  const auto owner = moving_puma();
  const auto& problem = dynamic_cast<const PositionTrackingProblem&>(*owner);
  const double dt = 0.01, theta_gain = 0.25, omega = 3.0;
  auto stepper = builtin_plugins().stepper("mni", Config().set("theta", theta_gain));
  const auto noise = make_constant_disturbance(omega);
  SimulateOptions options;
  options.t0 = 0.0;
  options.tf = 2 * dt;  // samples k = 0, 1: one update
  options.dt = dt;
  const Eigen::VectorXd theta0 = problem.default_initial_state();
  VelocityLevel velocity(problem);
  const Result result = simulate(velocity, *stepper, *noise, theta0, options);

  REQUIRE(result.summary.status == RunStatus::Completed);
  REQUIRE(result.trace.size() == 2);
  const Eigen::MatrixXd J = jacobian_at(problem.chain(), theta0);
  const Eigen::VectorXd theta_dot1 = pinv(J) * ((1 + theta_gain) * problem.path().velocity(0.0) -
                                                dt * omega * Eigen::Vector3d::Ones());
  const Eigen::VectorXd theta1 = theta0 + dt * theta_dot1;
  CHECK((stepper->x() - theta_dot1).norm() < 1e-12);
  CHECK((result.x_final - theta1).norm() < 1e-14);
  CHECK(result.trace[0].residual < 1e-15);  // the task starts on the path
  const double error1 =
      (end_effector_position(problem.chain(), theta1) - problem.path().position(dt)).norm();
  CHECK(result.trace[1].residual == Approx(error1).epsilon(1e-12));
  CHECK(result.summary.steps == 1);
  CHECK(result.summary.problem == "puma560-tricuspid (velocity level)");
}

TEST_CASE("velocity level: NRI's velocity solves the sample's equation exactly", "[velocity]") {
  const auto owner = moving_puma();
  const auto& problem = dynamic_cast<const PositionTrackingProblem&>(*owner);
  auto stepper = builtin_plugins().stepper("nri");
  const auto zero = make_zero_disturbance();
  SimulateOptions options;
  options.tf = 0.03;
  options.dt = 0.01;
  const Eigen::VectorXd theta0 = problem.default_initial_state();
  std::vector<Eigen::VectorXd> seen;
  struct Keep final : Observer {
    std::vector<Eigen::VectorXd>* out;
    const Problem* problem = nullptr;
    void on_start(const Problem& p, const SimulateOptions&) override { problem = &p; }
    void on_sample(const Sample&, const Eigen::VectorXd& x) override { out->push_back(x); }
  } keep;
  keep.out = &seen;
  VelocityLevel velocity(problem);
  simulate(velocity, *stepper, *zero, theta0, options, {&keep});

  REQUIRE(seen.size() == 3);
  CHECK(keep.problem == &problem);  // observers see the tracking problem, not the velocity equation
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd theta_dot = (seen[k + 1] - seen[k]) / options.dt;
    const Eigen::MatrixXd J = jacobian_at(problem.chain(), seen[k]);
    CHECK((J * theta_dot - problem.path().velocity(k * options.dt)).norm() < 1e-12);
  }
  CHECK_THROWS_AS(
      simulate(velocity, *stepper, *zero, Eigen::VectorXd::Zero(2), options),
      std::invalid_argument);
}
