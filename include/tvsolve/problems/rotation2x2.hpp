// The classic 2×2 benchmark of the zeroing-dynamics literature:
//   A(t) = [sin t, cos t; −cos t, sin t],   b(t) = [sin 2t; cos 2t].
// A(t) is a rotation (orthogonal for every t, σ_min = σ_max = 1), so the
// problem is perfectly conditioned and x*(t) = A(t)ᵀ b(t) = [−cos 3t; sin 3t].
#pragma once

#include "tvsolve/linear_problem.hpp"

namespace tvsolve {

class Rotation2x2 final : public LinearProblem {
 public:
  Rotation2x2() : LinearProblem(2, 2) {}

  std::string name() const override { return "rotation2x2"; }
  void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q(double t, Eigen::Ref<Eigen::VectorXd> out) const override;
  void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const override;

  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override;
};

}  // namespace tvsolve
