// The fast path: Cholesky of the normal matrix J Jᵀ or Jᵀ J (normal_equations.hpp,
// no shift), checked, with cod behind it. The normal matrix squares the
// condition number, so its answer loses about cond(J)² · eps: this backend
// answers only when J is safely conditioned and hands the step to cod otherwise.
//
// The check is in stages (docs/backends.md). An upper bound on cond(J) read
// off the factor costs O(k) (its O(k²) part rides inside the factorization);
// when it is below the limit, J is well conditioned for certain. When it is
// not, a sharper bound (one O(k²) sweep), and only then Hager's estimate (a
// dozen solves with the factor) decide.
#include "tvsolve/backends/dense.hpp"
#include "tvsolve/c_locale.hpp"

#include "cod.hpp"
#include "normal_equations.hpp"

#include <algorithm>
#include <cstdio>

namespace tvsolve {
namespace {

// Room for the longest message, so that writing it allocates nothing.
constexpr std::size_t kMessageCapacity = 160;

class NormalCholeskyPseudoInverse final : public detail::DenseBackend {
 public:
  explicit NormalCholeskyPseudoInverse(const PseudoInverseOptions& options)
      : DenseBackend(options), fallback_(options) {
    message_.reserve(kMessageCapacity);
  }

  std::string name() const override { return "cholesky"; }

 private:
  FactorStatus factorize_finite(const Eigen::MatrixXd& J) override {
    fallback_.reserve(J.rows(), J.cols());  // a first fallback mid-run then allocates nothing
    normal_equations_.form(J);
    char text[kMessageCapacity];
    if (normal_equations_.factor_in_place()) {
      // Above 1 / rank threshold J would not have full numerical rank.
      const double limit = std::min(options_.max_condition, 1.0 / relative_rank_threshold());
      if (normal_equations_.condition_bound() <= limit) return fast_path();
      if (normal_equations_.sharper_condition_bound() <= limit) return fast_path();
      const double estimate = normal_equations_.condition_estimate();
      if (estimate <= limit) return fast_path();
      c_snprintf(text, sizeof text,
                    "cholesky: J is ill-conditioned (estimated cond %.1e > %g), used cod",
                    estimate, limit);
    } else {
      c_snprintf(text, sizeof text,
                    "cholesky: the normal matrix %s is not positive definite (J is "
                    "rank-deficient or nearly so), used cod",
                    normal_equations_.wide() ? "J J^T" : "J^T J");
    }
    message_ = text;
    use_fallback_ = true;
    fallback_.factorize(J);
    rank_ = fallback_.rank();
    return FactorStatus::Ok;
  }

  FactorStatus fast_path() {
    use_fallback_ = false;
    rank_ = static_cast<int>(normal_equations_.size());
    return FactorStatus::Ok;
  }

  void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                        Eigen::Ref<Eigen::VectorXd> dx) override {
    if (use_fallback_)
      fallback_.solve(r, dx);
    else
      normal_equations_.solve(r, dx);
  }

  detail::NormalEquations normal_equations_;
  detail::CodPseudoInverse fallback_;
  bool use_fallback_ = false;
};

}  // namespace

std::unique_ptr<PseudoInverse> make_normal_cholesky_pseudo_inverse(
    const PseudoInverseOptions& options) {
  return std::make_unique<NormalCholeskyPseudoInverse>(options);
}

}  // namespace tvsolve
