// The cod backend's class, for the backends that keep one as their fallback
// (cholesky) and size it ahead of its first use.
#pragma once

#include "dense_backend.hpp"

namespace tvsolve::detail {

// Eigen's complete orthogonal decomposition J P = Q [T 0; 0 0] Z, T upper
// triangular rank × rank, so J⁺ r = P Zᵀ [T⁻¹ (Qᵀ r)_top; 0]. Rank-revealing
// (column-pivoted QR) and backward stable; Z adds little to the QR unless J
// is wide or rank-deficient.
class CodPseudoInverse final : public DenseBackend {
 public:
  explicit CodPseudoInverse(const PseudoInverseOptions& options) : DenseBackend(options) {}

  std::string name() const override { return "cod"; }

  // Sizes every buffer for J of this shape now, so that a first factorize
  // at this shape (a fallback in the middle of a run) allocates nothing.
  void reserve(Eigen::Index rows, Eigen::Index cols);

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override;
  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override;

  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_;
  Eigen::VectorXd q_transpose_r_;
  Eigen::VectorXd permuted_dx_;
};

}  // namespace tvsolve::detail
