// The default backend: Eigen's complete orthogonal decomposition
//   J P = Q [T 0; 0 0] Z,  T upper triangular rank × rank,
// so J⁺ r = P Zᵀ [T⁻¹ (Qᵀ r)_top; 0]. Rank-revealing (column-pivoted QR),
// backward stable, about twice the cost of a QR.
#include "tvsolve/backends/dense.hpp"

#include "dense_backend.hpp"

namespace tvsolve {
namespace {

class CodPseudoInverse final : public detail::DenseBackend {
 public:
  explicit CodPseudoInverse(const PseudoInverseOptions& options) : DenseBackend(options) {}

  std::string name() const override { return "cod"; }

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    // Relative to the largest pivot |R₀₀| (the largest column norm), which
    // stands in for σ_max. Set before compute: Z is built for this rank.
    cod_.setThreshold(relative_rank_threshold());
    cod_.compute(J);
    rank_ = static_cast<int>(cod_.rank());
    return FactorStatus::Ok;
  }

  // Eigen's cod.solve() allocates four temporaries per call; the same steps
  // on member buffers keep a real-time step loop free of heap allocation.
  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    const Eigen::Index rank = rank_;
    const Eigen::Index cols = dx.size();

    q_transpose_r_ = r;
    cod_.householderQ().setLength(rank).transpose().applyThisOnTheLeft(q_transpose_r_, workspace_);

    permuted_dx_.resize(cols);
    permuted_dx_.head(rank) = q_transpose_r_.head(rank);
    cod_.matrixT().topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solveInPlace(
        permuted_dx_.head(rank));
    permuted_dx_.tail(cols - rank).setZero();
    if (rank < cols) apply_z_transpose(permuted_dx_);

    dx.noalias() = cod_.colsPermutation() * permuted_dx_;
  }

  // y ← Zᵀ y. Z is the product of `rank` Householder reflectors; reflector k
  // acts on entry k and the trailing cols − rank entries, its essential part
  // stored in row k of matrixQTZ() right of column rank (Eigen's layout,
  // CompleteOrthogonalDecomposition::applyZAdjointOnTheLeftInPlace).
  void apply_z_transpose(Eigen::VectorXd& y) const {
    const Eigen::Index rank = rank_;
    const Eigen::Index tail = y.size() - rank;
    for (Eigen::Index k = 0; k < rank; ++k) {
      const auto essential = cod_.matrixQTZ().row(k).tail(tail).transpose();
      const double tau = cod_.zCoeffs()(k);
      const double w = y(k) + essential.dot(y.tail(tail));
      y(k) -= tau * w;
      y.tail(tail) -= (tau * w) * essential;
    }
  }

  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_;
  Eigen::VectorXd q_transpose_r_;
  Eigen::VectorXd permuted_dx_;
  Eigen::VectorXd workspace_;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_cod_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<CodPseudoInverse>(options);
}

}  // namespace tvsolve
