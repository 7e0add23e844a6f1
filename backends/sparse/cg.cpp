// `cg`: conjugate gradients on the normal equations, matrix-free (Eigen's recurrence, below).
//   m ≤ n: J Jᵀ y = r, dx = Jᵀ y   (dx ∈ range(Jᵀ): the minimum-norm correction)
//   m > n: Jᵀ J dx = Jᵀ r          (the least-squares solution)
// G = J Jᵀ or Jᵀ J is applied as two products with J, never formed (for m ≤ n,
// J's values are copied into row order once a sample, so that the product by
// rows, made once an iteration, reads them in sequence). The last
// samples' solutions give the next one's initial guess (tvsolve/solve_history.hpp).
#include "tvsolve/backends/sparse.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/solve_history.hpp"
#include "tvsolve/sparse_products.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace tvsolve {
namespace {
class NormalOperator;
}  // namespace
}  // namespace tvsolve

namespace Eigen::internal {
template <>
struct traits<tvsolve::NormalOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace tvsolve {
namespace {

// G as an operator Eigen's iterative solvers accept (Eigen's "matrix-free
// solvers" recipe): an EigenBase whose product is ours.
class NormalOperator : public Eigen::EigenBase<NormalOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  Eigen::Index rows() const { return size_; }
  Eigen::Index cols() const { return size_; }

  template <typename Rhs>
  Eigen::Product<NormalOperator, Rhs, Eigen::AliasFreeProduct> operator*(
      const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<NormalOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  void set(const Eigen::SparseMatrix<double>& J, const SparseRowView& rows) {
    J_ = &J;
    rows_ = &rows;
    wide_ = J.rows() <= J.cols();
    size_ = wide_ ? J.rows() : J.cols();
    between_.setZero(wide_ ? J.cols() : J.rows());
    row_values_ = nullptr;
  }
  // J's values in row order (SparseRowView::transpose_values), this sample's; wide only.
  void use_row_values(const double* row_values) { row_values_ = row_values; }

  // dst += alpha G v.
  void apply_add(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> dst,
                 double alpha) const {
    ++products_;
    if (wide_) {
      multiply_transpose(*J_, v, between_);
      if (row_values_)
        rows_->multiply_add_row_values(row_values_, between_, dst, alpha);
      else
        rows_->multiply_add(*J_, between_, dst, alpha);
    } else {
      rows_->multiply(*J_, v, between_);
      multiply_transpose_add(*J_, between_, dst, alpha);
    }
  }

  long products() const { return products_; }

 private:
  const Eigen::SparseMatrix<double>* J_ = nullptr;
  const SparseRowView* rows_ = nullptr;
  const double* row_values_ = nullptr;
  bool wide_ = true;
  Eigen::Index size_ = 0;
  mutable Eigen::VectorXd between_;  // Jᵀ v (wide) or J v (tall)
  mutable long products_ = 0;
};

// The preconditioner of the recurrence (conjugate_gradient, below), as an Eigen solver: none,
// the inverse diagonal of G, or a factor of an earlier G.
class Preconditioning {
 public:
  using Scalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  template <typename M>
  Preconditioning& compute(const M& m) {
    size_ = m.rows();
    return *this;
  }
  Eigen::Index rows() const { return size_; }
  Eigen::Index cols() const { return size_; }

  template <typename Rhs>
  const Eigen::Solve<Preconditioning, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const {
    return Eigen::Solve<Preconditioning, Rhs>(*this, b.derived());
  }
  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    if (factor_)
      factor_->solve(b, x);
    else if (inverse_diagonal_)
      x = inverse_diagonal_->cwiseProduct(b);
    else
      x = b;
  }

  void use(const Eigen::VectorXd* inverse_diagonal, NormalFactor* factor) {
    inverse_diagonal_ = inverse_diagonal;
    factor_ = factor;
  }

 private:
  Eigen::Index size_ = 0;
  const Eigen::VectorXd* inverse_diagonal_ = nullptr;
  NormalFactor* factor_ = nullptr;
};

}  // namespace
}  // namespace tvsolve

namespace Eigen::internal {

template <typename Rhs>
struct generic_product_impl<tvsolve::NormalOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<tvsolve::NormalOperator, Rhs,
                                generic_product_impl<tvsolve::NormalOperator, Rhs>> {
  using Scalar = typename Product<tvsolve::NormalOperator, Rhs>::Scalar;
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const tvsolve::NormalOperator& lhs, const Rhs& rhs,
                            const Scalar& alpha) {
    lhs.apply_add(rhs, dst, alpha);
  }
};

}  // namespace Eigen::internal

namespace tvsolve {
namespace {

// The vectors of a solve, kept from one solve to the next.
struct CgVectors {
  Eigen::VectorXd residual, p, z, tmp;
};

struct CgOutcome {
  int iterations = 0;
  double error = 0.0;  // the recurrence's ||b - G y|| / ||b||
};

// Eigen's conjugate_gradient (Eigen/src/IterativeLinearSolvers/ConjugateGradient.h, 3.4) step for
// step: the same operations in the same order, hence the same bits, but on vectors kept from one
// solve to the next. Eigen's makes its four vectors of G's size at every solve, which for a large
// J are fresh pages at every sample (their faults and zeroing showed in a profile at 10^6).
// A product `tmp = G v` is Eigen's: tmp zeroed, then tmp += 1 · G v.
CgOutcome conjugate_gradient(const NormalOperator& G, const Preconditioning& precond,
                             const Eigen::VectorXd& rhs, Eigen::VectorXd& x, int max_iterations,
                             double tolerance, CgVectors& v) {
  CgOutcome out;
  v.tmp.setZero(rhs.size());
  G.apply_add(x, v.tmp, 1.0);
  v.residual = rhs - v.tmp;  // the initial residual
  const double rhs_norm2 = rhs.squaredNorm();
  if (rhs_norm2 == 0) {
    x.setZero();
    return out;
  }
  const double threshold =
      std::max(tolerance * tolerance * rhs_norm2, std::numeric_limits<double>::min());
  double residual_norm2 = v.residual.squaredNorm();
  if (residual_norm2 < threshold) {
    out.error = std::sqrt(residual_norm2 / rhs_norm2);
    return out;
  }
  v.p = precond.solve(v.residual);  // the first search direction
  double abs_new = v.residual.dot(v.p);
  int i = 0;
  while (i < max_iterations) {
    v.tmp.setZero();
    G.apply_add(v.p, v.tmp, 1.0);
    const double alpha = abs_new / v.p.dot(v.tmp);
    x += alpha * v.p;
    v.residual -= alpha * v.tmp;
    residual_norm2 = v.residual.squaredNorm();
    if (residual_norm2 < threshold) break;
    v.z = precond.solve(v.residual);
    const double abs_old = abs_new;
    abs_new = v.residual.dot(v.z);
    const double beta = abs_new / abs_old;
    v.p = v.z + beta * v.p;
    ++i;
  }
  out.error = std::sqrt(residual_norm2 / rhs_norm2);
  out.iterations = i;
  return out;
}

}  // namespace

const OptionsSchema<CgOptions>& CgOptions::settings() {
  static const auto schema =
      OptionsSchema<CgOptions>("cg")
          .real("tolerance", &CgOptions::tolerance,
                "stop when ||b - G y|| <= tolerance * ||b|| (G = J J^T, b = r)",
                Range::open(0.0, 1.0))
          .integer("max_iterations", &CgOptions::max_iterations,
                   "iterations per solve (a retry with a fresh lagged factor included) before it "
                   "counts as not converged",
                   Range::at_least(1))
          .choice("preconditioner", &CgOptions::preconditioner,
                  {{"none", CgPreconditioner::None},
                   {"jacobi", CgPreconditioner::Jacobi},
                   {"lagged", CgPreconditioner::Lagged}},
                  "none; jacobi: the diagonal of J J^T; lagged: a CHOLMOD factor of an earlier "
                  "sample's normal matrix (needs CHOLMOD)")
          .integer("refresh_iterations", &CgOptions::refresh_iterations,
                   "lagged: refactor at the next sample once a solve takes more iterations",
                   Range::at_least(1))
          .boolean("warm_start", &CgOptions::warm_start,
                   "start from the previous samples' solutions (m <= n; see history)")
          .integer("history", &CgOptions::history,
                   "warm_start: start from the combination of the last `history` solutions whose "
                   "right-hand sides best fit the new one (least squares); 0: the previous y",
                   Range::closed(0, CgOptions::kMaxHistory));
  return schema;
}

const char* to_string(CgPreconditioner preconditioner) {
  switch (preconditioner) {
    case CgPreconditioner::None: return "none";
    case CgPreconditioner::Jacobi: return "jacobi";
    case CgPreconditioner::Lagged: return "lagged";
  }
  return "?";
}

namespace {

// What cg keeps of a pattern: its rows, for the products with J.
struct RowsAnalysis final : PatternAnalysis {
  explicit RowsAnalysis(const SparsityPattern& pattern) : rows(pattern) {}
  SparseRowView rows;
};

class Cg final : public CgBackend {
 public:
  Cg(const CgOptions& options, NormalFactorMaker lagged_factor)
      : options_(options), history_(options.warm_start ? options.history : 0) {
    std::string why;
    if (!options.IsValid(&why)) throw std::invalid_argument(why);
    if (options.preconditioner == CgPreconditioner::Lagged) {
      if (!lagged_factor)
        throw std::invalid_argument(
            "cg: preconditioner 'lagged' needs CHOLMOD, which is not compiled in (tvsolve was "
            "built without SuiteSparse); use jacobi or none");
      factor_ = lagged_factor();
    }
  }

  std::string name() const override { return "cg"; }
  bool iterative() const override { return true; }
  const CgOptions& options() const override { return options_; }
  long preconditioner_factorizations() const override { return factorizations_; }
  long operator_products() const override { return op_.products(); }

 private:
  std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern& pattern) override {
    return std::make_shared<RowsAnalysis>(pattern);
  }

  void adopt(const SparsityPattern& pattern,
             const std::shared_ptr<const PatternAnalysis>& analysis) override {
    rows_ = std::static_pointer_cast<const RowsAnalysis>(analysis);
    wide_ = pattern.rows() <= pattern.cols();
    const Eigen::Index size = wide_ ? pattern.rows() : pattern.cols();
    y_.setZero(size);
    rhs_.setZero(size);
    inverse_diagonal_.setZero(size);
    op_.set(jacobian(), rows_->rows);  // jacobian() keeps its address; its values change
    preconditioning_.compute(op_);
    if (factor_) factor_->analyze(jacobian(), analysis_cache());
    start_over();
  }

  // The warm start and the history of solves, so that a resumed run continues bit
  // for bit (a lagged factor is not saved: a resumed run makes a fresh one at its
  // first sample).
  void save_state(std::map<std::string, Eigen::VectorXd>& parts) const override {
    if (!have_guess_) return;
    parts["y"] = y_;
    history_.save(parts, "history.");
  }
  void restore_state(const std::map<std::string, Eigen::VectorXd>& parts) override {
    // Taken up at the next solve: a dense J is analyzed only at its first factorize.
    restored_ = parts.count("y") ? parts : std::map<std::string, Eigen::VectorXd>();
  }

  // A run starts from zero and with a factor of its own: its results must
  // not depend on what ran before it.
  void start_over() override {
    y_.setZero();
    have_guess_ = false;
    history_.forget();
    factor_stale_ = true;
  }

  FactorStatus factorize_values(const Eigen::SparseMatrix<double>& J) override {
    rank_ = -1;  // an iteration does not reveal it
    preconditioning().use(nullptr, nullptr);
    if (wide_) {
      row_values_.resize(J.nonZeros());
      rows_->rows.transpose_values(J, row_values_.data());
      op_.use_row_values(row_values_.data());
    }
    // Tall J: no Jacobi scaling (see solve_factorized).
    if (options_.preconditioner == CgPreconditioner::Jacobi && wide_) {
      rows_->rows.row_squared_norms_row_values(row_values_.data(), inverse_diagonal_);
      // A zero row (column) leaves G singular; its entry stays 1 and the
      // iteration, not the preconditioner, reports the failure.
      inverse_diagonal_ = inverse_diagonal_.unaryExpr([](double d) { return d > 0 ? 1.0 / d : 1.0; });
      preconditioning().use(&inverse_diagonal_, nullptr);
    }
    factored_now_ = false;
    if (factor_) {
      if (factor_stale_) {
        const FactorStatus status = refresh(J);
        if (status != FactorStatus::Ok) return status;
      }
      preconditioning().use(nullptr, factor_.get());
    }
    return FactorStatus::Ok;
  }

  FactorStatus refresh(const Eigen::SparseMatrix<double>& J) {
    const FactorStatus status = factor_->factorize(J, 0.0);
    ++factorizations_;
    factor_stale_ = status != FactorStatus::Ok;
    factored_now_ = status == FactorStatus::Ok;
    if (status != FactorStatus::Ok)
      message_ = "cg: the lagged preconditioner could not factorize J J^T: " + factor_->message();
    return status;
  }

  SolveReport solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                               Eigen::Ref<Eigen::VectorXd> dx) override {
    const Eigen::SparseMatrix<double>& J = jacobian();
    if (wide_)
      rhs_ = r;
    else
      multiply_transpose(J, r, rhs_);
    // For m > n the iterate is dx itself: from zero and unscaled it stays in
    // range(Jᵀ), so that a rank-deficient J still gets the minimum-norm
    // least-squares step; a warm start or a diagonal scaling would leave it
    // (for m ≤ n, dx = Jᵀ y is in range(Jᵀ) whatever y is).
    if (!restored_.empty()) {  // a warm start saved by a checkpoint
      const Eigen::VectorXd& y = restored_.at("y");
      if (y.size() != y_.size())
        throw std::invalid_argument(name() + ": the saved warm start has " +
                                    std::to_string(y.size()) + " entries, the system " +
                                    std::to_string(y_.size()));
      history_.restore(restored_, "history.", y_.size());
      y_ = y;
      have_guess_ = true;
      restored_.clear();
    }
    if (!options_.warm_start || !have_guess_ || !wide_) y_.setZero();
    else history_.form(rhs_, y_);  // history = 0 (or empty): y_ as it is
    const bool may_retry = factor_ && !factored_now_;
    if (may_retry) guess_ = y_;
    SolveReport report = iterate(options_.max_iterations);
    // A stale factor may be what failed: refresh it and try again, within what is left of
    // the solve's max_iterations (the retry is part of the solve, not a second budget).
    const int left = options_.max_iterations - report.iterations;
    if (!report.converged && may_retry && left > 0) {
      if (refresh(J) == FactorStatus::Ok) {
        preconditioning().use(nullptr, factor_.get());
        y_ = guess_;
        const SolveReport again = iterate(left);
        report.iterations += again.iterations;
        report.relative_residual = again.relative_residual;
        report.converged = again.converged;
      }
    }
    if (factor_ && report.iterations > options_.refresh_iterations) factor_stale_ = true;
    have_guess_ = report.converged;
    if (!have_guess_) history_.forget();
    else if (wide_) history_.add(rhs_, y_);
    if (wide_)
      multiply_transpose(J, y_, dx);
    else
      dx = y_;
    return report;
  }

  SolveReport iterate(int max_iterations) {
    const long before = op_.products();
    const CgOutcome outcome = conjugate_gradient(op_, preconditioning_, rhs_, y_, max_iterations,
                                                 options_.tolerance, vectors_);
    SolveReport report;
    // One product makes the initial residual; each iteration makes one more.
    report.iterations = static_cast<int>(std::max(0L, op_.products() - before - 1));
    // Eigen stops on the residual its recurrence updates; the true one, one
    // product away, is what is reported and checked (on an ill-conditioned G
    // the two part ways).
    G_y_.setZero(rhs_.size());
    op_.apply_add(y_, G_y_, 1.0);
    const double rhs_norm = rhs_.norm();
    report.relative_residual = rhs_norm > 0 ? (rhs_ - G_y_).norm() / rhs_norm : 0.0;
    report.converged = outcome.error <= options_.tolerance &&
                       report.relative_residual <= kTrueResidualSlack * options_.tolerance;
    if (!report.converged)
      message_ = "cg: " + std::to_string(report.iterations) + " iterations reached a relative " +
                 "residual of " + format_number(report.relative_residual) +
                 ", above the tolerance " + format_number(options_.tolerance) +
                 " (preconditioner " + to_string(options_.preconditioner) + ")";
    return report;
  }

  Preconditioning& preconditioning() { return preconditioning_; }

  const CgOptions options_;
  std::unique_ptr<NormalFactor> factor_;
  std::shared_ptr<const RowsAnalysis> rows_;
  NormalOperator op_;
  Preconditioning preconditioning_;
  CgVectors vectors_;
  Eigen::VectorXd y_, rhs_, inverse_diagonal_;
  std::vector<double> row_values_;  // J's values in row order (m ≤ n), this sample's
  Eigen::VectorXd guess_;  // the initial guess, kept for a retry with a fresh factor
  Eigen::VectorXd G_y_;
  // The true residual may exceed the recurrence's by rounding; beyond this
  // factor of the tolerance the solve has not converged.
  static constexpr double kTrueResidualSlack = 10.0;
  bool wide_ = true;
  bool have_guess_ = false;
  SolveHistory history_;
  std::map<std::string, Eigen::VectorXd> restored_;  // a checkpoint's warm start, until the next solve
  bool factor_stale_ = true;   // refresh the lagged factor at the next factorize
  bool factored_now_ = false;  // the lagged factor is of this sample's J
  long factorizations_ = 0;
};

}  // namespace

std::unique_ptr<CgBackend> make_cg_pseudo_inverse(const CgOptions& options,
                                                  NormalFactorMaker lagged_factor) {
  return std::make_unique<Cg>(options, std::move(lagged_factor));
}

}  // namespace tvsolve
