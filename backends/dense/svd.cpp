// Thin SVD J = U Σ Vᵀ, solved through the truncated SVD
//   J⁺ r = V_r Σ_r⁻¹ U_rᵀ r   (r = numerical rank).
// The most robust backend and the slowest.
//
// JacobiSVD rather than BDCSVD: the systems here are small (the paper's
// 10 × 11, arms of 6–7 joints), where Jacobi is the most accurate and where
// Eigen 3.4's BDCSVD hands over to a JacobiSVD it constructs anew on each
// compute (below 16 columns), paying allocations for no gain. Large dense
// systems are better served by cod.
#include "tvsolve/backends/dense.hpp"

#include "dense_backend.hpp"

namespace tvsolve {
namespace {

class SvdPseudoInverse final : public detail::DenseBackend {
 public:
  explicit SvdPseudoInverse(const PseudoInverseOptions& options) : DenseBackend(options) {}

  std::string name() const override { return "svd"; }

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    svd_.setThreshold(relative_rank_threshold());
    svd_.compute(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    rank_ = static_cast<int>(svd_.rank());
    coefficients_.resize(rank_);
    return FactorStatus::Ok;
  }

  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    coefficients_.noalias() = svd_.matrixU().leftCols(rank_).transpose() * r;
    coefficients_.array() /= svd_.singularValues().head(rank_).array();
    dx.noalias() = svd_.matrixV().leftCols(rank_) * coefficients_;
  }

  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd coefficients_;  // Σ_r⁻¹ U_rᵀ r
};

}  // namespace

std::unique_ptr<PseudoInverse> make_svd_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<SvdPseudoInverse>(options);
}

}  // namespace tvsolve
