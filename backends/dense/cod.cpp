// The default backend: Eigen's complete orthogonal decomposition (cod.hpp).
#include "cod.hpp"

#include "householder.hpp"
#include "tvsolve/backends/dense.hpp"

namespace tvsolve {
namespace detail {

void CodPseudoInverse::reserve(Eigen::Index rows, Eigen::Index cols) {
  if (cod_.rows() == rows && cod_.cols() == cols) return;
  cod_ = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(rows, cols);
  q_transpose_r_.resize(rows);
  permuted_dx_.resize(cols);
}

FactorStatus CodPseudoInverse::factorize_finite(const Eigen::MatrixXd& J) {
  // Relative to the largest pivot |R₀₀| (the largest column norm), which
  // stands in for σ_max. Set before compute: Z is built for this rank.
  cod_.setThreshold(relative_rank_threshold());
  cod_.compute(J);
  rank_ = static_cast<int>(cod_.rank());
  return FactorStatus::Ok;
}

// Eigen's cod.solve() allocates temporaries on every call; the same steps on
// member buffers keep a real-time step loop free of heap allocation.
void CodPseudoInverse::solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                                        Eigen::Ref<Eigen::VectorXd> dx) {
  const Eigen::Index rank = rank_;
  const Eigen::Index cols = dx.size();
  const Eigen::MatrixXd& qtz = cod_.matrixQTZ();

  // Qᵀ r: the reflectors after the rank-th do not touch the top `rank` entries.
  q_transpose_r_ = r;
  apply_q_transpose(qtz, cod_.hCoeffs(), rank, q_transpose_r_);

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

}  // namespace detail

std::unique_ptr<PseudoInverse> make_cod_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<detail::CodPseudoInverse>(options);
}

}  // namespace tvsolve
