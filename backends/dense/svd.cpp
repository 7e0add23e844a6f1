// The SVD J = U Σ Vᵀ, solved through the truncated SVD
//   J⁺ r = V_r Σ_r⁻¹ U_rᵀ r   (r = numerical rank).
// The most robust backend and the slowest.
//
// As Eigen's JacobiSVD does for a rectangular matrix, a column-pivoted QR
// first reduces J to a square triangular R (of Jᵀ when J is wide), and the
// one-sided Jacobi SVD runs on R: the singular values of R are those of J.
// The QR's reflectors are then applied to the one vector of the solve instead
// of being formed into U or V, which keeps the backend free of allocation at
// any size (JacobiSVD's own preconditioner forms them, allocating per block
// of 48 reflectors) and spares the products. JacobiSVD rather than BDCSVD:
// the systems here are small, where Jacobi is the most accurate and where
// Eigen 3.4's BDCSVD hands over to a JacobiSVD it constructs anew on each
// compute (below 16 columns).
#include "tvsolve/backends/dense.hpp"

#include "dense_backend.hpp"
#include "householder.hpp"

namespace tvsolve {
namespace {

class SvdPseudoInverse final : public detail::DenseBackend {
 public:
  explicit SvdPseudoInverse(const PseudoInverseOptions& options) : DenseBackend(options) {}

  std::string name() const override { return "svd"; }

 private:
  // Wide J (m ≤ n): Jᵀ P = Q R, so J = P Rᵀ Q₁ᵀ and with R = U_R Σ V_Rᵀ,
  //   J⁺ = Q₁ U_R Σ⁺ V_Rᵀ Pᵀ.
  // Tall J (m > n): J P = Q R, so J = Q₁ R Pᵀ and
  //   J⁺ = P V_R Σ⁺ U_Rᵀ Q₁ᵀ.
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    wide_ = J.rows() <= J.cols();
    if (wide_) {
      transposed_ = J.transpose();
      qr_.compute(transposed_);
    } else {
      qr_.compute(J);
    }
    const Eigen::Index k = std::min(J.rows(), J.cols());
    square_ = qr_.matrixQR().topLeftCorner(k, k).triangularView<Eigen::Upper>();
    svd_.setThreshold(relative_rank_threshold());
    svd_.compute(square_, Eigen::ComputeFullU | Eigen::ComputeFullV);
    rank_ = static_cast<int>(svd_.rank());
    coefficients_.resize(rank_);
    small_.resize(k);
    return FactorStatus::Ok;
  }

  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    const Eigen::Index k = square_.rows();
    const Eigen::VectorXd& sigma = svd_.singularValues();
    if (wide_) {
      small_.noalias() = qr_.colsPermutation().transpose() * r;  // Pᵀ r
      coefficients_.noalias() = svd_.matrixV().leftCols(rank_).transpose() * small_;
      coefficients_.array() /= sigma.head(rank_).array();
      dx.head(k).noalias() = svd_.matrixU().leftCols(rank_) * coefficients_;
      dx.tail(dx.size() - k).setZero();
      detail::apply_q(qr_.matrixQR(), qr_.hCoeffs(), k, dx);  // Q₁ (U_R c)
    } else {
      residual_ = r;
      detail::apply_q_transpose(qr_.matrixQR(), qr_.hCoeffs(), k, residual_);  // Q₁ᵀ r
      coefficients_.noalias() = svd_.matrixU().leftCols(rank_).transpose() * residual_.head(k);
      coefficients_.array() /= sigma.head(rank_).array();
      small_.noalias() = svd_.matrixV().leftCols(rank_) * coefficients_;
      dx.noalias() = qr_.colsPermutation() * small_;  // P (V_R c)
    }
  }

  bool wide_ = true;
  Eigen::MatrixXd transposed_;  // Jᵀ, when J is wide
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::MatrixXd square_;      // R, k × k
  Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::NoQRPreconditioner> svd_;
  Eigen::VectorXd coefficients_;  // Σ_r⁻¹ (the rotated r)
  Eigen::VectorXd small_, residual_;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_svd_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<SvdPseudoInverse>(options);
}

}  // namespace tvsolve
