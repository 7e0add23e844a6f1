// The normal equations shared by cholesky and dls: the smaller of J Jᵀ and
// Jᵀ J, shifted by s ≥ 0 and Cholesky-factored, then
//   m ≤ n:  dx = Jᵀ y,  (J Jᵀ + s I) y = r
//   m > n:  dx = (Jᵀ J + s I)⁻¹ Jᵀ r
// (the same dx for s > 0; for s = 0 both are J⁺ r when J has full rank).
#pragma once

#include <Eigen/Dense>

#include <algorithm>

namespace tvsolve::detail {

class NormalEquations {
 public:
  // Forms the lower triangle of the normal matrix (all that LLT and LDLT read)
  // and keeps a copy of J, which solve needs after the caller's J has changed.
  void form(const Eigen::MatrixXd& J) {
    wide_ = J.rows() <= J.cols();
    jacobian_ = J;
    const Eigen::Index size = std::min(J.rows(), J.cols());
    normal_.setZero(size, size);
    if (wide_)
      normal_.selfadjointView<Eigen::Lower>().rankUpdate(J);
    else
      normal_.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
  }

  // The unshifted normal matrix, lower triangle only; valid until factor().
  const Eigen::MatrixXd& normal() const { return normal_; }
  bool wide() const { return wide_; }

  // Factors normal + shift·I; false when that is not positive definite.
  bool factor(double shift) {
    normal_.diagonal().array() += shift;
    llt_.compute(normal_);
    return llt_.info() == Eigen::Success;
  }
  const Eigen::LLT<Eigen::MatrixXd>& llt() const { return llt_; }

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
  bool wide_ = true;
  Eigen::MatrixXd jacobian_;
  Eigen::MatrixXd normal_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd y_;
};

}  // namespace tvsolve::detail
