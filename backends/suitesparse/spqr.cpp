// `spqr`: dx = J⁺ r by SuiteSparseQR, analysis once per pattern.
//   m ≤ n: Jᵀ Π = Q R, so J = Π Rᵀ Qᵀ and the minimum-norm solution of
//          J dx = r is dx = Q R⁻ᵀ Πᵀ r (the Rᵀ solve, then the Q multiply);
//   m > n: J Π = Q R, and the least-squares solution is dx = Π R⁻¹ Qᵀ r.
// SuiteSparseQR_min2norm would redo the ordering and the analysis at every
// call. Here the fill-reducing ordering Π of a pattern is computed once and
// shared; A = Jᵀ Π (J Π) is assembled already permuted, so each backend's
// own symbolic analysis (SuiteSparseQR_symbolic, fixed ordering) is cheap,
// and every sample costs one SuiteSparseQR_numeric and the solve.
#include "tvsolve/backends/suitesparse.hpp"

#include "suitesparse_common.hpp"

#include <SuiteSparseQR.hpp>

#include <stdexcept>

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
      throw std::runtime_error("spqr: the analysis failed (" + suitesparse::status_text(c->status) +
                               ") for a " + p.describe() + " J");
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
      throw std::runtime_error("spqr: the symbolic analysis failed (" +
                               suitesparse::status_text(c_->status) + ")");
    permuted_.setZero(ordering_->A.cols);
  }

  FactorStatus factorize_values(const Eigen::SparseMatrix<double>& J) override {
    const double* from = J.valuePtr();
    const int* source = ordering_->source.data();
    double* to = values_.data();
    const auto nnz = static_cast<long>(values_.size());
#pragma omp parallel for schedule(static) if(nnz >= kParallelFrom)
    for (long k = 0; k < nnz; ++k) to[k] = from[source[k]];
    cholmod_sparse A = ordering_->A.view(values_.data());
    if (!SuiteSparseQR_numeric<double>(SPQR_DEFAULT_TOL, &A, qr_, c_.get())) {
      message_ = name() + ": SuiteSparseQR failed (" + suitesparse::status_text(c_->status) + ")";
      return FactorStatus::Unsupported;
    }
    rank_ = static_cast<int>(qr_->rank);
    const Eigen::Index full = std::min(J.rows(), J.cols());
    if (rank_ < full) {
      message_ = name() + ": J is rank-deficient (SPQR estimates rank " + std::to_string(rank_) +
                 " < " + std::to_string(full) + "), and spqr gives J^+ r only for full-rank J; " +
                 "the dense backends densify a J of up to 1e6 entries";
      return FactorStatus::Singular;
    }
    return FactorStatus::Ok;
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
      if (!solved) throw std::runtime_error("spqr: solve failed (" + suitesparse::status_text(c->status) + ")");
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
      if (!solved) throw std::runtime_error("spqr: solve failed (" + suitesparse::status_text(c->status) + ")");
    }
    return SolveReport{};
  }

  Common c_;
  std::shared_ptr<const SpqrOrdering> ordering_;
  SuiteSparseQR_factorization<double>* qr_ = nullptr;
  std::vector<double> values_;  // A's values, gathered from J in A's order
  Eigen::VectorXd permuted_;
};

}  // namespace

std::unique_ptr<SparseBackend> make_spqr_pseudo_inverse() { return std::make_unique<Spqr>(); }

}  // namespace tvsolve
