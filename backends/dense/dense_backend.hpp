// What every dense backend does around its own factorization, so that each
// backend file holds only its decomposition: refuse a non-finite J, keep the
// rank, report a rank-0 J as Singular (dx = 0), check sizes in solve, and
// densify a small sparse J so that sparse problems can be checked against cod.
#pragma once

#include "tvsolve/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tvsolve::detail {

// Factories throw, like the steppers' factories, rather than build a backend
// that would misbehave later.
inline const PseudoInverseOptions& validated(const PseudoInverseOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  return options;
}

// A sparse J is densified up to this many entries m·n (8 MB of doubles, e.g.
// 1000 x 1000): enough to check a small sparse problem against cod, far below
// where a dense decomposition of it would stop being a few seconds.
constexpr double kMaxDensifiedEntries = 1e6;

class DenseBackend : public PseudoInverse {
 public:
  // A sparse J (of at most kMaxDensifiedEntries) is copied into a dense
  // buffer kept between calls, then factorized as a dense one.
  FactorStatus factorize(const Eigen::SparseMatrix<double>& J) final {
    std::string why;
    if (!accepts(JacobianStorage::Sparse, J.rows(), J.cols(), &why)) {
      status_ = FactorStatus::Unsupported;
      message_ = why;
      return status_;
    }
    densified_ = J;
    return factorize(densified_);
  }

  FactorStatus factorize(const Eigen::MatrixXd& J) final {
    rows_ = J.rows();
    cols_ = J.cols();
    rank_ = 0;
    message_.clear();
    if (!all_finite(J)) {
      status_ = FactorStatus::NonFinite;
      message_ = name() + ": J has a non-finite entry, " + first_non_finite(J);
      return status_;
    }
    // Entries whose squares would overflow or underflow (in normal matrices, in
    // Householder norms) are first brought near 1 by a power of two, exact both
    // ways: J = Ĵ / scale_, so J⁺ r = scale_ · Ĵ⁺ r (a fuzz finding: cod and
    // cholesky returned NaN with status Ok for entries near 1e188).
    scale_ = 1.0;
    const double largest = J.size() == 0 ? 0.0 : J.cwiseAbs().maxCoeff();
    if (largest > 0x1p400 || (largest > 0.0 && largest < 0x1p-400)) {
      // 2^1074 (a denormal J) is not a double; 2^1000 lifts even that above 2^-400.
      scale_ = std::ldexp(1.0, std::min(-std::ilogb(largest), 1000));
      scaled_.noalias() = J * scale_;
    }
    // An empty J has rank 0; no decomposition needs to see it.
    status_ = J.size() == 0 ? FactorStatus::Singular
                            : factorize_finite(scale_ == 1.0 ? J : scaled_);
    if (status_ == FactorStatus::Ok && rank_ == 0) status_ = FactorStatus::Singular;
    return status_;
  }

  bool accepts(JacobianStorage storage, Eigen::Index rows, Eigen::Index cols,
               std::string* why) const override {
    const double entries = static_cast<double>(rows) * static_cast<double>(cols);
    if (storage == JacobianStorage::Dense || entries <= kMaxDensifiedEntries) return true;
    if (why)
      *why = name() + " is a dense backend: it densifies a sparse J of at most 1e6 entries, and " +
             std::to_string(rows) + " x " + std::to_string(cols) + " would be " +
             std::to_string(static_cast<long long>(entries * 8 / 1e6)) +
             " MB (use a sparse backend: spqr, cholmod or cg)";
    return false;
  }

  SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::VectorXd> dx) final {
    if (status_ != FactorStatus::Ok && status_ != FactorStatus::Singular) {
      // No J to solve with: say so in dx rather than return a plausible zero.
      dx.setConstant(std::numeric_limits<double>::quiet_NaN());
      return SolveReport{0, std::numeric_limits<double>::quiet_NaN(), false};
    }
    if (r.size() != rows_ || dx.size() != cols_)
      throw std::invalid_argument(name() + ": solve needs r of size " + std::to_string(rows_) +
                                  " and dx of size " + std::to_string(cols_) + ", got " +
                                  std::to_string(r.size()) + " and " + std::to_string(dx.size()));
    if (status_ == FactorStatus::Singular) {
      dx.setZero();
      return SolveReport{};
    }
    solve_factorized(r, dx);
    if (scale_ != 1.0) dx *= scale_;
    // ‖J⁺ r‖ can exceed the doubles when ‖r‖/σ_min does: no Ok answer then.
    if (!dx.allFinite() && r.allFinite())
      return SolveReport{0, std::numeric_limits<double>::infinity(), false};
    return SolveReport{};
  }

  int rank() const final {
    return status_ == FactorStatus::Ok || status_ == FactorStatus::Singular ? rank_ : 0;
  }

 protected:
  explicit DenseBackend(const PseudoInverseOptions& options) : options_(validated(options)) {}

  // Called with a finite J; sets rank_ (and message_ when there is something
  // to say). Returns Ok, or Singular when no solve is possible.
  virtual FactorStatus factorize_finite(const Eigen::MatrixXd& J) = 0;
  // dx = J⁺ r with sizes already checked and status Ok.
  virtual void solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                                Eigen::Ref<Eigen::VectorXd> dx) = 0;

  // Singular values below this times σ_max count as zero.
  double relative_rank_threshold() const {
    if (options_.rank_tolerance >= 0.0) return options_.rank_tolerance;
    return static_cast<double>(std::max(rows_, cols_)) * std::numeric_limits<double>::epsilon();
  }

  // The power of two factorize_finite's J was multiplied by (1: none); a
  // backend whose options are absolute, as the damping λ, scales them by it.
  double scale() const { return scale_; }

  const PseudoInverseOptions options_;
  int rank_ = 0;

 private:
  // x − x is 0 for a finite x and NaN otherwise, and Eigen's vectorized sum
  // of them is 0 or NaN (Eigen's allFinite() tests entry by entry: 3–5× slower).
  static bool all_finite(const Eigen::MatrixXd& J) { return (J.array() - J.array()).sum() == 0.0; }

  static std::string first_non_finite(const Eigen::MatrixXd& J) {
    for (Eigen::Index j = 0; j < J.cols(); ++j)
      for (Eigen::Index i = 0; i < J.rows(); ++i)
        if (!std::isfinite(J(i, j)))
          return "J(" + std::to_string(i) + ", " + std::to_string(j) + ") = " +
                 (std::isnan(J(i, j)) ? "nan" : J(i, j) > 0 ? "inf" : "-inf");
    return "";
  }

  Eigen::Index rows_ = 0;
  Eigen::Index cols_ = 0;
  Eigen::MatrixXd densified_;  // a sparse J as dense, kept so that its buffer is reused
  double scale_ = 1.0;
  Eigen::MatrixXd scaled_;
};

}  // namespace tvsolve::detail
