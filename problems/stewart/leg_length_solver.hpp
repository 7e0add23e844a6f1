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

class LegLengthEquation final : public Problem {
 public:
  LegLengthEquation(const StewartPlatform& platform, LegLengthUnknowns unknowns)
      : platform_(platform), unknowns_(unknowns) {}
  // The target of the next solve (the problem is fixed during one solve).
  void aim(const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Matrix3d& rotation);
  PlatformPose pose(const Eigen::VectorXd& x) const;

  std::string name() const override { return "stewart-leg-lengths"; }
  int rows() const override { return 6; }
  int cols() const override { return unknowns_ == LegLengthUnknowns::Position ? 3 : 6; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;

 private:
  const StewartPlatform& platform_;
  LegLengthUnknowns unknowns_;
  Vector6d b_ = Vector6d::Zero();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
};

// Owns the equation and its stepper, so that repeated solves do not allocate.
class LegLengthSolver {
 public:
  LegLengthSolver(const StewartPlatform& platform, LegLengthUnknowns unknowns);
  // Solves from `pose` (updated in place to the last iterate). Converged when
  // the largest leg residual (full pose) or the largest step entry (held
  // orientation, whose residual need not vanish) is below options.tolerance.
  ForwardKinematicsReport solve(const Eigen::Ref<const Eigen::VectorXd>& b, PlatformPose& pose,
                                const ForwardKinematicsOptions& options);

 private:
  LegLengthEquation equation_;
  std::unique_ptr<Stepper> newton_;
  Eigen::VectorXd x_, no_disturbance_;
};

}  // namespace tvsolve::detail
