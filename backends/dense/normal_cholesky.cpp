// The fast path: Cholesky of the normal matrix J Jᵀ or Jᵀ J (normal_equations.hpp,
// no shift), checked, with cod behind it. The normal matrix squares the
// condition number, so its answer loses about cond(J)² · eps: this backend
// answers only when J is safely conditioned and hands the step to cod otherwise.
#include "tvsolve/backends/dense.hpp"

#include "dense_backend.hpp"
#include "normal_equations.hpp"

#include <algorithm>
#include <cstdio>

namespace tvsolve {
namespace {

class NormalCholeskyPseudoInverse final : public detail::DenseBackend {
 public:
  explicit NormalCholeskyPseudoInverse(const PseudoInverseOptions& options)
      : DenseBackend(options), fallback_(make_cod_pseudo_inverse(options)) {}

  std::string name() const override { return "cholesky"; }

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    normal_equations_.form(J);
    if (normal_equations_.factor(0.0)) {
      const double estimate = normal_equations_.condition_estimate();
      // Above 1 / rank threshold J would not have full numerical rank.
      const double limit = std::min(options_.max_condition, 1.0 / relative_rank_threshold());
      if (estimate <= limit) {
        use_fallback_ = false;
        rank_ = static_cast<int>(normal_equations_.normal().rows());
        return FactorStatus::Ok;
      }
      char text[160];
      std::snprintf(text, sizeof text,
                    "cholesky: J is ill-conditioned (estimated cond %.1e > %g), used cod",
                    estimate, limit);
      message_ = text;
    } else {
      message_ = std::string("cholesky: the normal matrix ") +
                 (normal_equations_.wide() ? "J J^T" : "J^T J") +
                 " is not positive definite (J is rank-deficient or nearly so), used cod";
    }
    use_fallback_ = true;
    fallback_->factorize(J);
    rank_ = fallback_->rank();
    return FactorStatus::Ok;
  }

  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    if (use_fallback_)
      fallback_->solve(r, dx);
    else
      normal_equations_.solve(r, dx);
  }

  detail::NormalEquations normal_equations_;
  std::unique_ptr<PseudoInverse> fallback_;
  bool use_fallback_ = false;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_normal_cholesky_pseudo_inverse(
    const PseudoInverseOptions& options) {
  return std::make_unique<NormalCholeskyPseudoInverse>(options);
}

}  // namespace tvsolve
