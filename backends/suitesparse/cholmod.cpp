// `cholmod`: dx = Jᵀ (J Jᵀ + λ² I)⁻¹ r (m ≤ n) or (Jᵀ J + λ² I)⁻¹ Jᵀ r (m > n)
// with a supernodal CHOLMOD factor of the normal matrix (cholmod_normal_factor.cpp).
// λ = 0 gives J⁺ r for full-rank J; the factor's diagonal guards against
// an ill-conditioned J, whose normal equations would lose cond(J)² · eps.
#include "tvsolve/backends/suitesparse.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/sparse_products.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tvsolve {

const OptionsSchema<CholmodOptions>& CholmodOptions::settings() {
  static const auto schema =
      OptionsSchema<CholmodOptions>("cholmod")
          .real("damping", &CholmodOptions::damping,
                "the damping lambda: factor J J^T + lambda^2 I (0: exact J^+ r)",
                Range::at_least(0.0))
          .real("max_condition", &CholmodOptions::max_condition,
                "undamped: refuse J whose estimated cond(J) exceeds this", Range::above(1.0));
  return schema;
}

namespace {

class Cholmod final : public SparseBackend {
 public:
  explicit Cholmod(const CholmodOptions& options)
      : options_(options), factor_(make_cholmod_normal_factor()) {
    std::string why;
    if (!options.IsValid(&why)) throw std::invalid_argument(why);
  }

  std::string name() const override { return "cholmod"; }
  bool exact() const override { return options_.damping == 0.0; }

 private:
  std::string analysis_key() const override { return factor_->analysis_key(); }
  std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern& pattern) override {
    return factor_->make_analysis(pattern);
  }
  void adopt(const SparsityPattern& pattern,
             const std::shared_ptr<const PatternAnalysis>& analysis) override {
    factor_->adopt(pattern, analysis);
    wide_ = pattern.rows() <= pattern.cols();
    normal_rhs_.setZero(wide_ ? pattern.rows() : pattern.cols());
    y_.setZero(normal_rhs_.size());
  }

  FactorStatus factorize_values(const Eigen::SparseMatrix<double>& J) override {
    // J here is scale() times the caller's J, so the damping scales with it.
    const double lambda = options_.damping * scale();
    const FactorStatus status = factor_->factorize(J, lambda * lambda);
    if (status != FactorStatus::Ok) {
      message_ = name() + ": " + factor_->message();
      return status;
    }
    if (lambda == 0.0) {
      // Two estimates of cond(J), each of which can only err low: the factor's
      // diagonal (rcond ≥ 1/cond(G) = 1/cond(J)²), and a test solve.
      const double by_diagonal = 1.0 / std::sqrt(factor_->rcond());
      const double by_test = test_condition(J);
      const double condition = std::max(by_diagonal, by_test);
      if (!(condition <= options_.max_condition)) {
        message_ = name() + ": J is ill-conditioned or rank-deficient (cond(J) >= " +
                   format_number(condition) + " by the factor's " +
                   (by_test > by_diagonal ? "test solve" : "diagonal") + ", > max_condition " +
                   format_number(options_.max_condition) +
                   "): its normal equations would lose cond(J)^2 * eps; use spqr, or damping > 0";
        return FactorStatus::Singular;
      }
    }
    rank_ = static_cast<int>(std::min(J.rows(), J.cols()));
    return FactorStatus::Ok;
  }

  // Solves G y = G z for a fixed z with entries in [1, 2): the relative error
  // of y is about cond(G) · eps = cond(J)² · eps, so √(error / eps) estimates
  // cond(J). It catches what the diagonal misses: a rank-deficient J whose
  // factor's tiny pivots look harmless (1 in about 1500 products of thin
  // random factors, in the conformance suite). One solve and two products
  // with J per factorization.
  double test_condition(const Eigen::SparseMatrix<double>& J) {
    const Eigen::Index size = y_.size();
    if (probe_.size() != size) {
      probe_.resize(size);
      for (Eigen::Index i = 0; i < size; ++i)
        probe_[i] = 1.0 + std::fmod(0.618033988749895 * static_cast<double>(i + 1), 1.0);
    }
    between_.resize(wide_ ? J.cols() : J.rows());
    image_.resize(size);
    if (wide_) {  // G z = J (Jᵀ z)
      multiply_transpose(J, probe_, between_);
      image_.noalias() = J * between_;
    } else {      // G z = Jᵀ (J z)
      between_.noalias() = J * probe_;
      multiply_transpose(J, between_, image_);
    }
    factor_->solve(image_, y_);
    const double error = (y_ - probe_).norm() / probe_.norm();
    return std::sqrt(error / std::numeric_limits<double>::epsilon());
  }

  SolveReport solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                               Eigen::Ref<Eigen::VectorXd> dx) override {
    if (wide_) {
      factor_->solve(r, y_);
      multiply_transpose(jacobian(), y_, dx);
    } else {
      multiply_transpose(jacobian(), r, normal_rhs_);
      factor_->solve(normal_rhs_, dx);
    }
    return SolveReport{};
  }

  const CholmodOptions options_;
  std::unique_ptr<NormalFactor> factor_;
  bool wide_ = true;
  Eigen::VectorXd normal_rhs_, y_;
  Eigen::VectorXd probe_, between_, image_;  // the test solve's z, Jᵀ z (or J z), and G z
};

}  // namespace

std::unique_ptr<SparseBackend> make_cholmod_pseudo_inverse(const CholmodOptions& options) {
  return std::make_unique<Cholmod>(options);
}

}  // namespace tvsolve
