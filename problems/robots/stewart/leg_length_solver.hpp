// Forward kinematics of the platform as an equation the library's own NRI
// stepper solves: f(x) = ‖l_i(pose(x))‖ − b_i, i = 1…6, with
//   x = c            (the orientation held at R_ref: 6 equations, 3 unknowns, so NRI's
//                     minimum-norm least-squares step is Gauss–Newton), or
//   x = [c; φ]       (the full pose, R = exp(φ) R_ref: J = [M_c, M_ω J_l(φ)] with J_l
//                     the left Jacobian of SO(3), since M's rotation columns act on a
//                     left-multiplied rotation).
// Warm-started from the pose it is given. Private to problems/stewart/.
#pragma once

#include "tvsolve/problems/stewart.hpp"
#include "tvsolve/stepper.hpp"

#include <memory>

namespace tvsolve::detail {

enum class LegLengthUnknowns { Position, Pose };

// The target of a solve — the leg lengths b and the reference rotation — is a
// parameter of the run, kept in its workspace (set with aim()); the equation
// itself is immutable.
class LegLengthEquation final : public Problem {
 public:
  LegLengthEquation(const StewartPlatform& platform, LegLengthUnknowns unknowns)
      : platform_(platform), unknowns_(unknowns) {}
  // Sets the target of the evaluations that use `workspace`.
  void aim(ProblemWorkspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& b,
           const Eigen::Matrix3d& rotation) const;
  PlatformPose pose(const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Eigen::Matrix3d& rotation) const;
  std::unique_ptr<ProblemWorkspace> make_workspace() const override;

  std::string name() const override { return "stewart-leg-lengths"; }
  int rows() const override { return 6; }
  int cols() const override { return unknowns_ == LegLengthUnknowns::Position ? 3 : 6; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;

 private:
  const StewartPlatform& platform_;
  LegLengthUnknowns unknowns_;
};

// Owns the equation, its workspace (the target) and its NRI stepper, solving
// with the given backend (the run's, so that --backend reaches the inner
// solve; null: COD). The stepper is bound to the equation member: not copied
// or moved.
class LegLengthSolver {
 public:
  LegLengthSolver(const StewartPlatform& platform, LegLengthUnknowns unknowns,
                  std::unique_ptr<PseudoInverse> backend = nullptr);
  LegLengthSolver(const LegLengthSolver&) = delete;
  LegLengthSolver& operator=(const LegLengthSolver&) = delete;
  // Solves from `pose` (updated in place to the last iterate). Converged when
  // the largest leg residual (full pose) or the largest step entry (held
  // orientation, whose residual need not vanish) is below options.tolerance.
  ForwardKinematicsReport solve(const Eigen::Ref<const Eigen::VectorXd>& b, PlatformPose& pose,
                                const ForwardKinematicsOptions& options);

 private:
  LegLengthEquation equation_;
  std::shared_ptr<ProblemWorkspace> target_;  // of equation_, shared with newton_: aim() sets it
  std::unique_ptr<Stepper> newton_;
  StepperState start_;  // x = the warm start, no updates made
  Eigen::VectorXd x_, no_disturbance_;
};

}  // namespace tvsolve::detail
