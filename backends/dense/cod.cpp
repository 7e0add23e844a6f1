// The default backend: Eigen's complete orthogonal decomposition
//   J P = Q [T 0; 0 0] Z,  T upper triangular rank × rank,
// so J⁺ r = P Zᵀ [T⁻¹ (Qᵀ r)_top; 0]. Rank-revealing (column-pivoted QR) and
// backward stable; Z adds little to the QR unless J is wide or rank-deficient.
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

  // Eigen's cod.solve() allocates temporaries on every call (its Householder
  // products allocate per reflector for a vector); the same steps on member
  // buffers keep a real-time step loop free of heap allocation.
  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    const Eigen::Index rank = rank_;
    const Eigen::Index rows = r.size();
    const Eigen::Index cols = dx.size();
    const Eigen::MatrixXd& qtz = cod_.matrixQTZ();

    // Qᵀ r: Q = H₀ ⋯ H_{rank−1}, reflector k stored below the diagonal of
    // column k. The later reflectors do not touch the top `rank` entries.
    q_transpose_r_ = r;
    for (Eigen::Index k = 0; k < rank; ++k)
      reflect(q_transpose_r_(k), q_transpose_r_.tail(rows - k - 1), qtz.col(k).tail(rows - k - 1),
              cod_.hCoeffs()(k));

    permuted_dx_.resize(cols);
    permuted_dx_.head(rank) = q_transpose_r_.head(rank);
    cod_.matrixT().topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solveInPlace(
        permuted_dx_.head(rank));
    permuted_dx_.tail(cols - rank).setZero();

    // Zᵀ: Z = Z₀ ⋯ Z_{rank−1}; Z_k acts on entry k and the trailing
    // cols − rank entries, its essential part stored in row k right of
    // column rank (Eigen's applyZAdjointOnTheLeftInPlace, for one vector).
    if (rank < cols)
      for (Eigen::Index k = 0; k < rank; ++k)
        reflect(permuted_dx_(k), permuted_dx_.tail(cols - rank),
                qtz.row(k).tail(cols - rank).transpose(), cod_.zCoeffs()(k));

    dx.noalias() = cod_.colsPermutation() * permuted_dx_;
  }

  // [head; tail] ← (I − τ v vᵀ) [head; tail] with v = [1; essential].
  template <class Tail, class Essential>
  static void reflect(double& head, Tail tail, const Essential& essential, double tau) {
    const double w = head + essential.dot(tail);
    head -= tau * w;
    tail -= (tau * w) * essential;
  }

  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_;
  Eigen::VectorXd q_transpose_r_;
  Eigen::VectorXd permuted_dx_;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_cod_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<CodPseudoInverse>(options);
}

}  // namespace tvsolve
