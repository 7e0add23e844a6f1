// The normal equations shared by cholesky and dls: G, the smaller of J Jᵀ and
// Jᵀ J, shifted by s ≥ 0 and Cholesky-factored, then
//   m ≤ n:  dx = Jᵀ y,  (J Jᵀ + s I) y = r
//   m > n:  dx = (Jᵀ J + s I)⁻¹ Jᵀ r
// (the same dx for s > 0; for s = 0 both are J⁺ r when J has full rank).
// All buffers are members: once sized, nothing here allocates.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace tvsolve::detail {

class NormalEquations {
 public:
  // Forms G and keeps a copy of J, which solve needs after the caller's J has
  // changed. A full product, not a symmetric rank update: Eigen's rankUpdate
  // measured 2–4× slower at 10 × 11 and 200 × 220.
  void form(const Eigen::MatrixXd& J) {
    wide_ = J.rows() <= J.cols();
    jacobian_ = J;
    if (wide_)
      normal_.noalias() = J * J.transpose();
    else
      normal_.noalias() = J.transpose() * J;
  }

  // G plus the shifts factored so far.
  const Eigen::MatrixXd& normal() const { return normal_; }
  bool wide() const { return wide_; }

  // Adds shift·I to the matrix and factors it; false when that is not
  // positive definite.
  bool factor(double shift) {
    normal_.diagonal().array() += shift;
    llt_.compute(normal_);
    return llt_.info() == Eigen::Success;
  }

  // After factor(0): an estimate of cond₂(J). For the symmetric G,
  // cond₂(J) = √cond₂(G) ≤ √cond₁(G), with ‖G⁻¹‖₁ estimated from a few solves
  // by the factor; the estimate is rarely low by more than a small factor.
  // The free alternative, max|Lᵢᵢ| / min|Lᵢᵢ| (a lower bound on cond(J)), is
  // not used: on exactly rank-deficient J it came out as low as 5e4.
  double condition_estimate() {
    const double norm1 = normal_.cwiseAbs().colwise().sum().maxCoeff();
    return std::sqrt(norm1 * inverse_norm1_estimate());
  }

  void solve(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::VectorXd> dx) {
    if (wide_) {
      y_ = r;
      llt_.solveInPlace(y_);
      dx.noalias() = jacobian_.transpose() * y_;
    } else {
      dx.noalias() = jacobian_.transpose() * r;
      llt_.solveInPlace(dx);
    }
  }

 private:
  // Hager's ascent over the unit vectors with Higham's alternating-sign
  // safeguard: the algorithm of LAPACK's dlacn2 and of Eigen's rcond(), which
  // allocates. G⁻ᵀ = G⁻¹.
  double inverse_norm1_estimate() {
    const Eigen::Index size = llt_.rows();
    probe_.setConstant(size, 1.0 / static_cast<double>(size));
    llt_.solveInPlace(probe_);
    double estimate = probe_.lpNorm<1>();
    if (size == 1) return estimate;

    Eigen::Index previous = -1;
    for (int iteration = 0; iteration < 4; ++iteration) {
      signs_ = (probe_.array() >= 0.0).select(Eigen::VectorXd::Ones(size), -1.0);
      llt_.solveInPlace(signs_);
      Eigen::Index next = 0;
      signs_.cwiseAbs().maxCoeff(&next);
      if (next == previous) break;
      probe_.setUnit(size, next);
      llt_.solveInPlace(probe_);
      const double candidate = probe_.lpNorm<1>();
      if (candidate <= estimate) break;
      estimate = candidate;
      previous = next;
    }
    for (Eigen::Index i = 0; i < size; ++i)
      probe_(i) = (i % 2 ? -1.0 : 1.0) *
                  (1.0 + static_cast<double>(i) / static_cast<double>(size - 1));
    llt_.solveInPlace(probe_);
    return std::max(estimate, 2.0 * probe_.lpNorm<1>() / (3.0 * static_cast<double>(size)));
  }

  bool wide_ = true;
  Eigen::MatrixXd jacobian_;
  Eigen::MatrixXd normal_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd y_;
  Eigen::VectorXd probe_, signs_;  // condition estimator
};

}  // namespace tvsolve::detail
