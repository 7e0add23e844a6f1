// Seed 000's velocity-level tracking, eqs. (29)–(30): at every sample the
// stepper solves the linear equation
//
//     J(θ_k) θ̇ = ṙ_d(t_k)
//
// for the joint velocity, and the joints are integrated, θ_{k+1} = θ_k + Δ θ̇_{k+1}.
// The stepper is unchanged: any rule of the common form runs at velocity
// level, keeping its own state (the θ̇ iterate, its accumulator).
#pragma once

#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/simulate.hpp"

namespace tvsolve {

// The velocity equation as a problem in θ̇,
//
//     f(θ̇, t) = J(θ_k) θ̇ − ṙ_d(t),  J_f_x = J(θ_k),  f_t = J̇ θ̇ − r̈_d(t),
//
// with J̇ = Σ_j ∂J/∂θ_j θ̇_j. The joint angles θ_k are a per-sample parameter:
// they live in the run's workspace, which VelocityLevel owns and shares with
// the stepper, set with set_joint_angles() before each step (the problem
// itself is immutable and shared). J̇ (along the θ̇ it is
// evaluated at) and r̈_d come from central differences of step h, since the
// library's chains and paths have analytic first derivatives only.
//
// `problem` is a position-tracking problem: 3 rows f = p(θ) − r_d(t), r_d its
// tracked_path() (Problem's contract), J(θ) its J_f_x — a DH arm's
// PositionTrackingProblem or a URDF chain's ChainTrackingProblem at task = position.
class VelocityEquation final : public Problem {
 public:
  // Throws std::invalid_argument unless h > 0 and `problem` has 3 rows and a
  // tracked path. Keeps a reference to `problem`.
  explicit VelocityEquation(const Problem& problem, double difference_step = 1e-6);

  std::string name() const override { return problem_.name() + "-velocity"; }
  int rows() const override { return 3; }
  int cols() const override { return problem_.cols(); }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& theta_dot, double t,
                const EvalRequest& request, Evaluation& out) const override;

  // θ_k of the evaluations that use `workspace` (one made by make_workspace).
  void set_joint_angles(ProblemWorkspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& theta) const;

 private:
  const Problem& problem_;
  double h_;
};

// The driver's velocity-level policy: the arm starts at rest, θ̇_0 = 0; each
// sample's residual is the position error ‖p(θ_k) − r_d(t_k)‖, the residual of
// the position-level form, so the two compare directly; observers receive θ_k
// and the position problem. ACTPU times the whole update: measurement, step
// and integration. Disturbance terms enter the velocity equation (3 rows).
// start() binds the stepper to the velocity equation this object holds: keep
// the formulation alive, and in place, while the stepper runs.
class VelocityLevel final : public Formulation {
 public:
  // `problem`: as VelocityEquation's.
  explicit VelocityLevel(const Problem& problem, double difference_step = 1e-6);
  VelocityLevel(const VelocityLevel&) = delete;
  VelocityLevel& operator=(const VelocityLevel&) = delete;

  const Problem& problem() const override { return problem_; }
  std::string describe() const override { return problem_.name() + " (velocity level)"; }
  int equation_rows() const override { return 3; }
  void start(Stepper& stepper, const Eigen::VectorXd& theta0) override;
  StepReport advance(Stepper& stepper, long k, double t, double dt,
                     const Eigen::Ref<const Eigen::VectorXd>& d_k, bool last) override;
  const Eigen::VectorXd& state() const override { return state_; }

 private:
  const Problem& problem_;
  VelocityEquation equation_;
  std::shared_ptr<ProblemWorkspace> workspace_;  // the run's, of equation_; holds θ_k
  Evaluation position_;  // for the measured position error
  Eigen::VectorXd theta_, state_;
};

}  // namespace tvsolve
