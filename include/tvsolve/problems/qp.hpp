// qp: the equality-constrained quadratic program of the zeroing-dynamics literature,
//
//     minimize ½ xᵀ Q(t) x + c(t)ᵀ x   subject to   A(t) x = b(t),
//
// through its KKT system: the unknowns z = (x, μ), the solution and the multipliers, and
//
//     K(t) z = r(t),   K = [Q Aᵀ; A 0],   r = [−c; b],
//
// a square linear problem (f = K z − r, J = K, f_t = K̇ z − ṙ). A(t), b(t) are the m x n
// random-smooth family (random_smooth.hpp: full row rank, σ_min(A) ≥ 1/2 at every t);
// Q(t) = Q0 + sin(ω5 t) Q1 + cos(ω6 t) Q2, Q0 = U diag(s) Uᵀ with s in [1, 2] and
// ‖Q1‖₂ = ‖Q2‖₂ = 1/4, so λ_min(Q(t)) ≥ 1/2: positive definite, on the null space of A in
// particular, which with A of full row rank makes K nonsingular and the minimizer unique.
// c(t) = c0 + sin(ω7 t) c1. The draws are counter-based (one seed, any platform).
#pragma once

#include "tvsolve/linear_problem.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/problems/random_smooth.hpp"

#include <cstdint>

namespace tvsolve {

class QuadraticProgram final : public LinearProblem {
 public:
  // Throws std::invalid_argument unless 1 <= m <= n <= 1000.
  QuadraticProgram(int n, int m, std::uint64_t seed);

  std::string name() const override;
  void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q(double t, Eigen::Ref<Eigen::VectorXd> out) const override;
  void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const override;

  // z*(t) = K(t)⁻¹ r(t), and ż*(t) = K⁻¹ (ṙ − K̇ z*): the derivative of K z* = r.
  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override;
  Eigen::VectorXd exact_derivative(double t) const;

  int variables() const { return n_; }
  int constraints() const { return m_; }
  void Q(double t, Eigen::Ref<Eigen::MatrixXd> out) const;

 private:
  int n_, m_;
  RandomSmoothSystem constraints_;  // A(t) x = b(t)
  Eigen::MatrixXd Q0_, Q1_, Q2_;
  Eigen::VectorXd c0_, c1_;
  double w_[3];  // ω5, ω6, ω7
};

// qp in the registry with its settings (problems/register.cpp).
void register_qp(ProblemRegistry& registry);

}  // namespace tvsolve
