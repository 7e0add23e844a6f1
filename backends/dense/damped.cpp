// Damped least squares (Levenberg–Marquardt, Nakamura–Hanafusa):
//   dx = Jᵀ (J Jᵀ + λ² I)⁻¹ r  (m ≤ n),   dx = (Jᵀ J + λ² I)⁻¹ Jᵀ r  (m > n),
// the same vector, minimizing ‖J dx − r‖² + λ² ‖dx‖². Not J⁺ r: directions with
// σ ≲ λ are damped instead of amplified, which keeps steps bounded near
// singular configurations. One Cholesky of the shifted normal matrix.
#include "tvsolve/backends/dense.hpp"

#include "dense_backend.hpp"
#include "normal_equations.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace tvsolve {
namespace {

class DampedPseudoInverse final : public detail::DenseBackend {
 public:
  explicit DampedPseudoInverse(const PseudoInverseOptions& options) : DenseBackend(options) {}

  std::string name() const override { return "dls"; }
  bool exact() const override { return false; }

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    normal_equations_.form(J);
    rank_ = rank_of_normal_matrix(J);
    if (!normal_equations_.factor(options_.damping * options_.damping)) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "dls: the damped normal matrix is not positive definite (J is rank-deficient "
                    "and lambda = %g is too small), dx = 0",
                    options_.damping);
      message_ = text;
      return FactorStatus::Singular;
    }
    return FactorStatus::Ok;
  }

  // The damping hides the rank, so it is read from the undamped normal matrix
  // G = J Jᵀ (or Jᵀ J) with a pivoted Cholesky (Eigen's LDLT pivots on the
  // largest remaining diagonal, which reveals the rank of a semidefinite G):
  // pivots dᵢ ≈ σᵢ², counted when above max(τ², max(m,n)·eps) · max dᵢ. The
  // floor is LAPACK dpstrf's rule; it means G resolves singular values only
  // down to about √(max(m,n)·eps) · σ_max (≈ 5e-8 σ_max for 10 × 11).
  int rank_of_normal_matrix(const Eigen::MatrixXd& J) {
    pivoted_.compute(normal_equations_.normal());
    const auto pivots = pivoted_.vectorD();
    const double largest = pivots.maxCoeff();
    if (!(largest > 0.0)) return 0;
    const double tau = relative_rank_threshold();
    const double floor = static_cast<double>(std::max(J.rows(), J.cols())) *
                         std::numeric_limits<double>::epsilon();
    const double threshold = std::max(tau * tau, floor) * largest;
    return static_cast<int>((pivots.array() > threshold).count());
  }

  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    normal_equations_.solve(r, dx);
  }

  detail::NormalEquations normal_equations_;
  Eigen::LDLT<Eigen::MatrixXd> pivoted_;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_damped_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<DampedPseudoInverse>(options);
}

}  // namespace tvsolve
