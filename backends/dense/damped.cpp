// Damped least squares (Levenberg–Marquardt, Nakamura–Hanafusa):
//   dx = Jᵀ (J Jᵀ + λ² I)⁻¹ r  (m ≤ n),   dx = (Jᵀ J + λ² I)⁻¹ Jᵀ r  (m > n),
// the same vector, minimizing ‖J dx − r‖² + λ² ‖dx‖². Not J⁺ r: directions with
// σ ≲ λ are damped instead of amplified, which keeps steps bounded near
// singular configurations. A Cholesky of the shifted normal matrix gives the
// step (normal_equations.hpp); one of the unshifted matrix, the rank.
#include "tvsolve/backends/dense.hpp"
#include "tvsolve/c_locale.hpp"

#include "dense_backend.hpp"
#include "normal_equations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace tvsolve {
namespace {

// Room for the message, so that writing it allocates nothing.
constexpr std::size_t kMessageCapacity = 160;

class DampedPseudoInverse final : public detail::DenseBackend {
 public:
  explicit DampedPseudoInverse(const PseudoInverseOptions& options) : DenseBackend(options) {
    message_.reserve(kMessageCapacity);
  }

  std::string name() const override { return "dls"; }
  bool exact() const override { return false; }

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    normal_equations_.form(J);
    rank_ = rank_of_normal_matrix(J);
    const double lambda = options_.damping * scale();  // λ for the scaled J (dense_backend.hpp)
    if (!normal_equations_.factor(lambda * lambda)) {
      char text[kMessageCapacity];
      c_snprintf(text, sizeof text,
                    "dls: the damped normal matrix is not positive definite (J is rank-deficient "
                    "and lambda = %g is too small), dx = 0",
                    options_.damping);
      message_ = text;
      return FactorStatus::Singular;
    }
    return FactorStatus::Ok;
  }

  // The damping hides the rank, so it is read from the undamped G = J Jᵀ (or
  // Jᵀ J), whose eigenvalues are σᵢ²: σᵢ counts when
  // σᵢ² > max(τ², (m + n)·eps) · σ_max². The floor is the rounding error of
  // forming G and of the eigensolver, so G resolves singular values only down
  // to about √((m + n)·eps) · σ_max (7e-8 σ_max for 10 × 11). A pivoted
  // Cholesky of G does not reveal the rank reliably (on exactly rank-deficient
  // J its first "zero" pivot reached 1e6 times that floor).
  //
  // The eigenvalues cost about as much as a cod, so a Cholesky of G and its
  // condition check go first (the bound, then the estimate, as cholesky's):
  // when cond(J) is 100 times below 1 / √threshold, J has full rank beyond
  // doubt and no eigenvalue is needed.
  int rank_of_normal_matrix(const Eigen::MatrixXd& J) {
    const double tau = relative_rank_threshold();
    const double rounding_floor =
        static_cast<double>(J.rows() + J.cols()) * std::numeric_limits<double>::epsilon();
    const double squared_threshold = std::max(tau * tau, rounding_floor);
    const auto size = static_cast<int>(normal_equations_.normal().rows());
    if (eigensolver_size_ != size) {
      // Sized now, so that its first use in the middle of a run allocates nothing. Made in
      // place: Eigen's sized constructor leaves its status unset, so moving it reads that.
      eigensolver_.emplace(size);
      eigensolver_size_ = size;
    }
    const double full_rank_below = 1.0 / (100.0 * std::sqrt(squared_threshold));
    if (normal_equations_.factor(0.0) &&
        (normal_equations_.condition_bound() < full_rank_below ||
         normal_equations_.sharper_condition_bound() < full_rank_below ||
         normal_equations_.condition_estimate() < full_rank_below))
      return size;

    eigensolver_->compute(normal_equations_.normal(), Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& eigenvalues = eigensolver_->eigenvalues();  // ascending
    const double largest = eigenvalues(size - 1);
    if (!(largest > 0.0)) return 0;
    return static_cast<int>((eigenvalues.array() > squared_threshold * largest).count());
  }

  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    normal_equations_.solve(r, dx);
  }

  detail::NormalEquations normal_equations_;
  std::optional<Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>> eigensolver_;
  int eigensolver_size_ = -1;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_damped_pseudo_inverse(const PseudoInverseOptions& options) {
  return std::make_unique<DampedPseudoInverse>(options);
}

}  // namespace tvsolve
