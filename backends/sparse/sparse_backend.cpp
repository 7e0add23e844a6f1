#include "tvsolve/backends/sparse_backend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tvsolve {
namespace {

// "J(3, 7) = nan" for the entry at `position` of a compressed J.
std::string entry_text(const Eigen::SparseMatrix<double>& J, Eigen::Index position) {
  const int* outer = J.outerIndexPtr();
  const Eigen::Index col = std::upper_bound(outer, outer + J.cols() + 1, position) - outer - 1;
  const double v = J.valuePtr()[position];
  return "J(" + std::to_string(J.innerIndexPtr()[position]) + ", " + std::to_string(col) +
         ") = " + (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
}

}  // namespace

void SparseBackend::take(const Eigen::SparseMatrix<double>& pattern) {
  bool made = false;
  entry_ = analysis_cache().find_or_make(analysis_key(), pattern,
                                         [this, &made](const SparsityPattern& p) {
                                           made = true;
                                           return make_analysis(p);
                                         });
  if (made) ++analyses_;
  J_ = pattern;
  adopt(*entry_.pattern, entry_.analysis);
}

void SparseBackend::analyze(const Eigen::SparseMatrix<double>& pattern) {
  start_over();
  const Eigen::SparseMatrix<double>* p = &pattern;
  if (!pattern.isCompressed()) {
    converted_ = pattern;
    converted_.makeCompressed();
    p = &converted_;
  }
  if (p->nonZeros() > 0 && !(entry_.pattern && entry_.pattern->matches(*p))) take(*p);
}

FactorStatus SparseBackend::factorize(const Eigen::MatrixXd& J) {
  converted_ = J.sparseView();
  return factorize(converted_);
}

FactorStatus SparseBackend::factorize(const Eigen::SparseMatrix<double>& J) {
  message_.clear();
  rank_ = 0;
  zero_ = false;
  rows_ = J.rows();
  cols_ = J.cols();
  const Eigen::SparseMatrix<double>* a = &J;
  if (!J.isCompressed()) {
    converted_ = J;
    converted_.makeCompressed();
    a = &converted_;
  }
  const double* values = a->valuePtr();
  const Eigen::Index nnz = a->nonZeros();
  // One pass over the values for all three questions: finite, all zero, how large
  // (J is streamed from memory at large sizes; docs/results/sparse-scaling.md).
  double largest = 0.0;
  for (Eigen::Index k = 0; k < nnz; ++k) {
    if (!std::isfinite(values[k])) {
      status_ = FactorStatus::NonFinite;
      message_ = name() + ": J has a non-finite entry, " + entry_text(*a, k);
      return status_;
    }
    largest = std::max(largest, std::abs(values[k]));
  }
  if (largest == 0.0 || a->rows() == 0 || a->cols() == 0) {
    // J⁺ = 0: no factorization needed, and solve answers dx = 0.
    zero_ = true;
    status_ = FactorStatus::Singular;
    return status_;
  }
  std::string note;
  if (!(entry_.pattern && entry_.pattern->matches(*a))) {
    if (entry_.pattern)
      note = name() + ": the pattern of J changed (" + entry_.pattern->describe() + " before, " +
             SparsityPattern(*a).describe() + " now): analyzed it again";
    start_over();
    take(*a);
  }
  // Entries whose squares would overflow or underflow (in J Jᵀ, in Householder
  // norms) are first brought near 1 by a power of two, exact both ways, as the
  // dense backends do: J = Ĵ / scale_, so J⁺ r = scale_ · Ĵ⁺ r.
  scale_ = 1.0;
  if (largest > 0x1p400 || largest < 0x1p-400)
    scale_ = std::ldexp(1.0, std::min(-std::ilogb(largest), 1000));
  double* kept = J_.valuePtr();
  if (scale_ == 1.0)
    std::copy(values, values + nnz, kept);
  else
    for (Eigen::Index k = 0; k < nnz; ++k) kept[k] = values[k] * scale_;
  status_ = factorize_values(J_);
  if (!note.empty()) message_ = message_.empty() ? note : note + "; " + message_;
  return status_;
}

SolveReport SparseBackend::solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                                 Eigen::Ref<Eigen::VectorXd> dx) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(status_ == FactorStatus::Ok || (status_ == FactorStatus::Singular && zero_))) {
    // No J to solve with: say so in dx rather than return a plausible zero.
    dx.setConstant(nan);
    return SolveReport{0, nan, false};
  }
  if (r.size() != rows_ || dx.size() != cols_)
    throw std::invalid_argument(name() + ": solve needs r of size " + std::to_string(rows_) +
                                " and dx of size " + std::to_string(cols_) + ", got " +
                                std::to_string(r.size()) + " and " + std::to_string(dx.size()));
  if (zero_) {
    dx.setZero();
    return SolveReport{};
  }
  // r too is brought near 1 by a power of two where its squares would under- or
  // overflow (Eigen's CG takes an r whose squared norm is 0 for r = 0): dx is linear in r.
  const double top = r.size() == 0 ? 0.0 : r.cwiseAbs().maxCoeff();
  double r_scale = 1.0;
  if (top > 0.0 && std::isfinite(top) && (top > 0x1p400 || top < 0x1p-400))
    r_scale = std::ldexp(1.0, std::min(-std::ilogb(top), 1000));
  SolveReport report;
  if (r_scale == 1.0) {
    report = solve_factorized(r, dx);
  } else {
    scaled_r_ = r * r_scale;
    report = solve_factorized(scaled_r_, dx);
    dx /= r_scale;
  }
  if (scale_ != 1.0) dx *= scale_;
  // ‖J⁺ r‖ can exceed the doubles when ‖r‖/σ_min does: no converged answer then.
  if (report.converged && !dx.allFinite() && r.allFinite()) {
    report.converged = false;
    report.relative_residual = std::numeric_limits<double>::infinity();
  }
  return report;
}

int SparseBackend::rank() const {
  return status_ == FactorStatus::Ok || status_ == FactorStatus::Singular ? rank_ : 0;
}

}  // namespace tvsolve
