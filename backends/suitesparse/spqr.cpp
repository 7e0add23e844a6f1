// `spqr`: dx = J⁺ r by SuiteSparseQR, analysis once per pattern.
//   m ≤ n: Jᵀ Π = Q R, so J = Π Rᵀ Qᵀ and the minimum-norm solution of
//          J dx = r is dx = Q R⁻ᵀ Πᵀ r (the Rᵀ solve, then the Q multiply);
//   m > n: J Π = Q R, and the least-squares solution is dx = Π R⁻¹ Qᵀ r.
// SuiteSparseQR_min2norm would redo the ordering and the analysis at every
// call. Here the fill-reducing ordering Π of a pattern is computed once and
// shared; A = Jᵀ Π (J Π) is assembled already permuted, so each backend's
// own symbolic analysis (SuiteSparseQR_symbolic, fixed ordering) is cheap,
// and every sample costs one SuiteSparseQR_numeric and the solve.
#include "tvsolve/parallel_for.hpp"
#include "tvsolve/backends/suitesparse.hpp"

#include "suitesparse_common.hpp"
#include "tvsolve/config.hpp"

#include <SuiteSparseQR.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace tvsolve {
namespace {

using suitesparse::Common;
using suitesparse::Long;
using suitesparse::LongCsc;

// What a pattern gives: Π, and the structure of A = Jᵀ Π (J Π) with, for
// each of its entries, where the value sits among J's values.
struct SpqrOrdering final : PatternAnalysis {
  bool wide = true;
  std::vector<Long> permutation;  // column k of A is column permutation[k] of Jᵀ (J)
  LongCsc A;
  std::vector<int> source;
};

// The columns of `unpermuted` (starts, indices, sources of each entry) in
// the order `permutation`.
void permute_columns(const std::vector<Long>& permutation, const int* starts, const int* indices,
                     const int* sources, Long rows, SpqrOrdering& out) {
  out.A.rows = rows;
  out.A.cols = static_cast<Long>(permutation.size());
  out.A.starts.assign(1, 0);
  out.A.starts.reserve(permutation.size() + 1);
  out.A.indices.reserve(static_cast<std::size_t>(starts[permutation.size()]));
  out.source.reserve(out.A.indices.capacity());
  for (const Long c : permutation) {
    for (int k = starts[c]; k < starts[c + 1]; ++k) {
      out.A.indices.push_back(indices[k]);
      out.source.push_back(sources ? sources[k] : k);
    }
    out.A.starts.push_back(static_cast<Long>(out.A.indices.size()));
  }
}

class Spqr final : public SparseBackend {
 public:
  ~Spqr() override { release(); }

  std::string name() const override { return "spqr"; }

 private:
  void release() {
    if (qr_) SuiteSparseQR_free<double>(&qr_, c_.get());
  }

  std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern& p) override {
    auto a = std::make_shared<SpqrOrdering>();
    a->wide = p.rows() <= p.cols();
    // The unpermuted A: Jᵀ through J's rows (wide), or J itself (tall).
    SparseRowView rows;
    const int *starts = p.column_starts().data(), *indices = p.row_indices().data();
    const int* sources = nullptr;
    Long a_rows = p.rows(), a_cols = p.cols();
    if (a->wide) {
      rows = SparseRowView(p);
      starts = rows.row_starts().data();
      indices = rows.column_indices().data();
      sources = rows.source().data();
      a_rows = p.cols();
      a_cols = p.rows();
    }
    const LongCsc unpermuted(a_rows, a_cols, starts, indices,
                             static_cast<std::size_t>(p.nonzeros()));
    // SPQR's default ordering (COLAMD, or AMD/METIS of AᵀA) through one
    // symbolic analysis; the values are not read.
    Common c;
    const std::vector<double> ignored(static_cast<std::size_t>(p.nonzeros()), 0.0);
    cholmod_sparse A = unpermuted.view(ignored.data());
    SuiteSparseQR_factorization<double>* qr =
        SuiteSparseQR_symbolic<double>(SPQR_ORDERING_DEFAULT, 1, &A, c.get());
    if (!qr)
      suitesparse::throw_failure(c->status, "spqr: the analysis of a " + p.describe() + " J");
    a->permutation.resize(static_cast<std::size_t>(a_cols));
    for (Long k = 0; k < a_cols; ++k) a->permutation[k] = qr->Q1fill ? qr->Q1fill[k] : k;
    SuiteSparseQR_free<double>(&qr, c.get());
    permute_columns(a->permutation, starts, indices, sources, a_rows, *a);
    return a;
  }

  void adopt(const SparsityPattern&, const std::shared_ptr<const PatternAnalysis>& analysis) override {
    ordering_ = std::static_pointer_cast<const SpqrOrdering>(analysis);
    values_.assign(ordering_->source.size(), 0.0);
    release();
    cholmod_sparse A = ordering_->A.view(values_.data());
    qr_ = SuiteSparseQR_symbolic<double>(SPQR_ORDERING_FIXED, 1, &A, c_.get());
    if (!qr_)
      suitesparse::throw_failure(c_->status, "spqr: the symbolic QR of a " +
                                                 std::to_string(ordering_->A.rows) + " x " +
                                                 std::to_string(ordering_->A.cols) + " J");
    permuted_.setZero(ordering_->A.cols);
  }

  FactorStatus factorize_values(const Eigen::SparseMatrix<double>& J) override {
    const double* from = J.valuePtr();
    const int* source = ordering_->source.data();
    double* to = values_.data();
    const auto nnz = static_cast<long>(values_.size());
    parallel_for(nnz, [&](long k) { to[k] = from[source[k]]; });
    cholmod_sparse A = ordering_->A.view(values_.data());
    if (!SuiteSparseQR_numeric<double>(SPQR_DEFAULT_TOL, &A, qr_, c_.get())) {
      message_ = name() + ": SuiteSparseQR's numeric QR of the " + std::to_string(J.rows()) +
                 " x " + std::to_string(J.cols()) + " J (" + std::to_string(J.nonZeros()) +
                 " entries) failed (" + suitesparse::status_text(c_->status) + ")";
      return suitesparse::failure_status(c_->status);
    }
    rank_ = static_cast<int>(qr_->rank);
    const Eigen::Index full = std::min(J.rows(), J.cols());
    const std::string advice = "), and spqr gives J^+ r only for full-rank J; the dense "
                               "backends densify a J of up to 1e6 entries";
    if (rank_ < full) {
      message_ = name() + ": J is rank-deficient (SPQR estimates rank " + std::to_string(rank_) +
                 " < " + std::to_string(full) + advice;
      return FactorStatus::Singular;
    }
    // SPQR finds the rank by Heath's rule (a column whose norm falls below its tolerance),
    // which misses some rank-deficient J: a 13 x 9 J of rank 8 (σ 0.82 and 4e-16) came out
    // of a clang build as rank 9, and a solve through that R is garbage. R's smallest
    // singular value, measured, settles it.
    const double sigma = smallest_singular_value_bound();
    if (sigma > qr_->tol) return FactorStatus::Ok;
    message_ = name() + ": J is rank-deficient (R's smallest singular value is at most " +
               format_number(sigma) + ", not above SPQR's tolerance " + format_number(qr_->tol) +
               advice;
    return FactorStatus::Singular;
  }

  SolveReport solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                               Eigen::Ref<Eigen::VectorXd> dx) override {
    const std::vector<Long>& p = ordering_->permutation;
    cholmod_common* c = c_.get();
    if (ordering_->wide) {
      // Πᵀ r, then w = R⁻ᵀ (Πᵀ r) padded to n, then dx = Q w.
      for (std::size_t k = 0; k < p.size(); ++k) permuted_[static_cast<Eigen::Index>(k)] = r[p[k]];
      cholmod_dense B = suitesparse::dense_view(permuted_.data(), permuted_.size());
      cholmod_dense* w = SuiteSparseQR_solve<double>(SPQR_RTX_EQUALS_ETB, qr_, &B, c);
      cholmod_dense* q = w ? SuiteSparseQR_qmult<double>(SPQR_QX, qr_, w, c) : nullptr;
      const bool solved = q != nullptr;
      if (solved) dx = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(q->x), dx.size());
      cholmod_l_free_dense(&w, c);  // sets w to null
      cholmod_l_free_dense(&q, c);
      if (!solved) suitesparse::throw_failure(c->status, "spqr: the solve");
    } else {
      // C = Qᵀ r, w = R⁻¹ C, dx = Π w.
      cholmod_dense B = suitesparse::dense_view(r.data(), r.size());
      cholmod_dense* qt = SuiteSparseQR_qmult<double>(SPQR_QTX, qr_, &B, c);
      cholmod_dense* w = qt ? SuiteSparseQR_solve<double>(SPQR_RETX_EQUALS_B, qr_, qt, c) : nullptr;
      const bool solved = w != nullptr;
      if (solved) {
        const double* x = static_cast<const double*>(w->x);
        for (std::size_t k = 0; k < p.size(); ++k) dx[p[k]] = x[k];
      }
      cholmod_l_free_dense(&qt, c);
      cholmod_l_free_dense(&w, c);
      if (!solved) suitesparse::throw_failure(c->status, "spqr: the solve");
    }
    return SolveReport{};
  }

  // An upper bound on σ_min(R), by three steps of inverse iteration on Rᵀ R (two triangular
  // solves each) from a fixed start: sqrt(‖v‖ / ‖(Rᵀ R)⁻¹ v‖) ≥ σ_min for every v, and it
  // reaches σ_min at once where σ_min is far below the next singular value, as in a
  // rank-deficient J. NaN when a solve fails or overflows.
  double smallest_singular_value_bound() {
    cholmod_common* c = c_.get();
    Eigen::VectorXd& v = probe_;  // kept: no allocation of ours per sample
    v.resize(qr_->nacols);
    std::uint64_t state = 0x9E3779B97F4A7C15ull;  // a fixed start: runs stay bit-identical
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      v[i] = 0.5 + static_cast<double>(state >> 11) * 0x1.0p-53;
    }
    double bound = std::numeric_limits<double>::quiet_NaN();
    for (int step = 0; step < 3; ++step) {
      v.normalize();
      cholmod_dense V = suitesparse::dense_view(v.data(), v.size());
      cholmod_dense* z = SuiteSparseQR_solve<double>(SPQR_RTX_EQUALS_B, qr_, &V, c);
      cholmod_dense* w = z ? SuiteSparseQR_solve<double>(SPQR_RX_EQUALS_B, qr_, z, c) : nullptr;
      const bool solved = w != nullptr;
      if (solved) v = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(w->x), v.size());
      cholmod_l_free_dense(&z, c);
      cholmod_l_free_dense(&w, c);
      const double grown = solved ? v.norm() : 0.0;
      if (!(grown > 0.0 && std::isfinite(grown))) return std::numeric_limits<double>::quiet_NaN();
      bound = 1.0 / std::sqrt(grown);
    }
    return bound;
  }

  Common c_;
  std::shared_ptr<const SpqrOrdering> ordering_;
  SuiteSparseQR_factorization<double>* qr_ = nullptr;
  std::vector<double> values_;  // A's values, gathered from J in A's order
  Eigen::VectorXd permuted_;
  Eigen::VectorXd probe_;  // the inverse iteration's vector
};

}  // namespace

std::unique_ptr<SparseBackend> make_spqr_pseudo_inverse() { return std::make_unique<Spqr>(); }

}  // namespace tvsolve
