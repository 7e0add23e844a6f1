// The normal equations shared by cholesky and dls: G, the smaller of J Jᵀ and
// Jᵀ J, shifted by s ≥ 0 and Cholesky-factored, then
//   m ≤ n:  dx = Jᵀ y,  (J Jᵀ + s I) y = r
//   m > n:  dx = (Jᵀ J + s I)⁻¹ Jᵀ r
// (the same dx for s > 0; for s = 0 both are J⁺ r when J has full rank).
// All buffers are members and every product works on pieces small enough
// for Eigen's stack buffers: once sized, nothing here allocates, at any size.
// Up to k = kSmallSize the kernels are plain loops on the column-major data
// (Eigen's blocked kernels pay fixed costs — packing, panels, the LLT's own
// 1-norm — that dominate at the sizes of a paper system or an arm); above it,
// Eigen's.
#pragma once

#include <Eigen/Dense>

namespace tvsolve::detail {

class NormalEquations {
 public:
  static constexpr Eigen::Index kSmallSize = 64;
  // From this size of G on (the smaller of J's sizes), the tiled kernels — G, its factor, Jᵀ y —
  // run on OMP_NUM_THREADS threads (all cores by default; one inside a batch worker), with the
  // same result on any number of them (tile_threads.hpp). Below it, fork and join cost more
  // than they save (bench/bench_dense_threads.cpp measures where).
  static constexpr Eigen::Index kParallelSize = 160;

  // Forms the lower triangle of G and keeps a copy of J, which solve needs
  // after the caller's J has changed.
  void form(const Eigen::MatrixXd& J);

  // G (its lower triangle; the strict upper one is not kept), until factor_in_place().
  const Eigen::MatrixXd& normal() const { return gram_; }
  // k, the size of G.
  Eigen::Index size() const { return factor_size_; }
  bool wide() const { return wide_; }

  // Factors G + shift·I; false when that is not positive definite.
  bool factor(double shift);
  // factor(0), but for a tiled G in G's own buffer, saving a copy of G: normal() is no longer
  // G afterwards (‖G‖₁, which the estimate needs, was taken from the tiles as they were formed).
  // For a backend that factors G once (cholesky). Small G are copied, as by factor(0).
  bool factor_in_place();

  // After factor(0): an upper bound on cond₂(J), from the factor L alone.
  // With M(L) the comparison matrix (|Lᵢᵢ| on the diagonal, −|Lᵢⱼ| off it),
  // ‖L⁻¹‖∞ ≤ ‖M(L)⁻¹‖∞ = max(M(L)⁻¹ e) (Higham, Accuracy and Stability, §8.3),
  // so cond₂(J) = ‖L‖₂ ‖L⁻¹‖₂ ≤ √trace(G) · √k · max(M(L)⁻¹ e). The vector
  // M(L)⁻¹ e is accumulated inside the factorization, beside the sums it
  // makes anyway (for k ≤ kSmallSize; a separate O(k²) sweep above), so the
  // bound costs O(k) here. It can exceed cond₂(J) by a factor exponential in
  // k, but on the Jacobians here it stays within a small factor of it
  // (docs/backends.md gives the measurements).
  double condition_bound() const;
  // A sharper bound for O(k²) more: ‖L⁻¹‖₂ ≤ √(‖L⁻¹‖₁ ‖L⁻¹‖∞), the 1-norm from
  // a backward sweep with M(L)ᵀ, in place of √k ‖L⁻¹‖∞. For the J the cheap
  // bound cannot certify (typically k ≳ 20, where the sweep is cheap beside
  // the factorization).
  double sharper_condition_bound();

  // After factor(0): an estimate of cond₂(J). For the symmetric G,
  // cond₂(J) = √cond₂(G) ≤ √cond₁(G), with ‖G⁻¹‖₁ estimated from a few solves
  // by the factor; the estimate is rarely low by more than a small factor.
  // The free alternative, max|Lᵢᵢ| / min|Lᵢᵢ| (a lower bound on cond(J)), is
  // not used: on exactly rank-deficient J it came out as low as 5e4.
  double condition_estimate();

  void solve(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::VectorXd> dx);

 private:
  // v ← (L Lᵀ)⁻¹ v with the factor of the last factor().
  void solve_with_factor(Eigen::Ref<Eigen::VectorXd> v) const;
  double inverse_norm1_estimate();
  // ‖G‖₁ from its lower triangle.
  double gram_norm1() const;

  // After factor(): the 1-norm of the inverse, from the factor.
  bool factor_prepared();

  bool wide_ = true;
  bool tiled_ = false;  // G was formed by tiles, with its column sums in column_sums_
  Eigen::Index factor_size_ = 0;
  int threads_ = 1;  // for this G: dense_threads() from kParallelSize on, else 1
  Eigen::MatrixXd jacobian_;
  Eigen::MatrixXd gram_;    // lower triangle of G
  // For a tiled G: column_sums_(p, c) = Σ |G(r, c)| over the rows r of tile row p (the upper
  // part read from the lower triangle by symmetry); each entry written by one tile.
  Eigen::MatrixXd column_sums_;
  Eigen::MatrixXd factor_;  // lower triangle: L of G + shift·I
  Eigen::VectorXd inverse_diagonal_;  // 1 / Lᵢᵢ
  Eigen::VectorXd comparison_;        // M(L)⁻¹ e, for the bound
  Eigen::VectorXd y_;
  Eigen::VectorXd probe_, signs_;  // condition estimator
};

}  // namespace tvsolve::detail
