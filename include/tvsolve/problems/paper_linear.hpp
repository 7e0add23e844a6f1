// The m×n time-varying linear system of seed 000, Section IV (eq. 28):
//   P_ab(t) = a + sin t (a = b),  cos t / (a − b) (a > b),  sin t / (a − b) (a < b),
//   q_a(t) = cos t (a odd),  sin t (a even),   with a, b counted from 1.
// The paper's case is m = 10, n = 11.
#pragma once

#include "tvsolve/linear_problem.hpp"

namespace tvsolve {

class PaperLinearSystem final : public LinearProblem {
 public:
  // Throws std::invalid_argument unless m, n >= 1.
  PaperLinearSystem(int m = 10, int n = 11);

  std::string name() const override { return "paper-linear"; }
  void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q(double t, Eigen::Ref<Eigen::VectorXd> out) const override;
  void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const override;

  // The minimum-norm solution P(t)⁺ q(t) (the exact solution when P has full row rank).
  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override { return minimum_norm_solution(t); }
};

}  // namespace tvsolve
