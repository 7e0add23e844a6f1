// Seed 000's velocity-level tracking, eqs. (29)–(30): at every sample the
// stepper solves the linear equation
//
//     J(θ_k) θ̇ = ṙ_d(t_k)
//
// for the joint velocity, and the joints are integrated, θ_{k+1} = θ_k + Δ θ̇_{k+1}.
// The stepper is unchanged: it is handed a frozen linear snapshot of this
// equation at every call and keeps its own state (the θ̇ iterate, its
// accumulator), so any rule of the common form runs at velocity level.
#pragma once

#include "tvsolve/linear_problem.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/simulate.hpp"

namespace tvsolve {

// The velocity equation of one sample, P θ̇ − q = 0, with P = J(θ_k), q = ṙ_d(t_k),
// Ṗ = J̇ = Σ_j ∂J/∂θ_j θ̇_j and q̇ = r̈_d(t_k); its value does not depend on t
// (the stepper evaluates it at t_k only).
class VelocitySnapshot final : public LinearProblem {
 public:
  // `difference_step` h (s) of the central differences that give J̇ (along the
  // current θ̇, J(θ ± hθ̇)) and r̈_d (ṙ_d(t ± h)): the library's paths and
  // chains have analytic first derivatives only. Throws std::invalid_argument
  // unless h > 0. Keeps a reference to `problem`, which must outlive it.
  explicit VelocitySnapshot(const PositionTrackingProblem& problem, double difference_step = 1e-6);

  std::string name() const override { return problem_.name() + "-velocity"; }
  // Freezes the equation at (θ_k, t_k); J̇ is formed along `theta_dot` only when
  // `with_rates` (rules that read f_t), otherwise Ṗ and q̇ are zero.
  void update(const Eigen::Ref<const Eigen::VectorXd>& theta,
              const Eigen::Ref<const Eigen::VectorXd>& theta_dot, double t, bool with_rates);
  // The end-effector position p(θ_k) of the last update.
  const Eigen::Vector3d& position() const { return position_; }

  void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q(double t, Eigen::Ref<Eigen::VectorXd> out) const override;
  void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const override;

 private:
  const PositionTrackingProblem& problem_;
  double h_;
  ChainWorkspace ws_;
  Eigen::MatrixXd P_, P_dot_, J_plus_, J_minus_;
  Eigen::VectorXd q_, q_dot_, theta_shifted_;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
};

// Runs the velocity-level scheme over the samples of `options`, as simulate()
// does for f(x, t) = 0: the same statuses, window and noise injection (Δ·ω_k or
// ω_k added to the stepper's bracket, now a velocity). The arm starts at rest,
// θ̇_0 = 0. Sample::residual is the position error ‖p(θ_k) − r_d(t_k)‖, the
// residual of the position-level form, so the two compare directly; observers
// receive θ_k and `problem`. Summary::actpu times the whole update — snapshot,
// step and integration. Throws std::invalid_argument as simulate() does.
Result simulate_velocity_level(const PositionTrackingProblem& problem, Stepper& stepper,
                               const Disturbance& disturbance, const Eigen::VectorXd& theta0,
                               const SimulateOptions& options,
                               const std::vector<Observer*>& observers = {},
                               double difference_step = 1e-6);

}  // namespace tvsolve
