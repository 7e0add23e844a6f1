// A seeded family of smooth, well-conditioned time-varying linear systems
//   P(t) = P0 + P1 sin(ω1 t) + P2 cos(ω2 t),   q(t) = q0 + q1 sin(ω3 t) + q2 cos(ω4 t),
// full row rank for every t by construction: P0 = U diag(s) Vᵀ with s in [1, 2]
// and ‖P1‖₂ = ‖P2‖₂ = 1/4, so by Weyl's inequality σ_min(P(t)) ≥ 1/2 and
// σ_max(P(t)) ≤ 5/2 — a condition number of at most 5, at every t. The draws
// are counter-based (disturbance.hpp), so a seed gives the same system on every
// platform and standard library.
#pragma once

#include "tvsolve/linear_problem.hpp"

#include <cstdint>

namespace tvsolve {

class RandomSmoothSystem final : public LinearProblem {
 public:
  // Throws std::invalid_argument unless 1 <= m <= n <= 1000.
  RandomSmoothSystem(int m, int n, std::uint64_t seed);

  std::string name() const override { return "random-smooth"; }
  void P(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q(double t, Eigen::Ref<Eigen::VectorXd> out) const override;
  void P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const override;

  // The minimum-norm solution P(t)⁺ q(t).
  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override { return minimum_norm_solution(t); }

  // σ_min(P0) − ‖P1‖₂ − ‖P2‖₂, a lower bound on σ_min(P(t)) for every t (≥ 1/2).
  double singular_value_floor() const { return floor_; }
  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  Eigen::MatrixXd P0_, P1_, P2_;
  Eigen::VectorXd q0_, q1_, q2_;
  double w_[4];  // ω1 … ω4
  double floor_;
};

}  // namespace tvsolve
