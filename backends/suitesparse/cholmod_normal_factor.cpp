// G = J Jᵀ + β I (m ≤ n) or Jᵀ J + β I (m > n) = L Lᵀ by CHOLMOD's supernodal
// Cholesky, from J itself: CHOLMOD factorizes A Aᵀ + β I of an unsymmetric A
// without forming the product, so A is J (wide) or Jᵀ (tall, its values
// gathered through the row structure of J). The ordering and symbolic
// analysis are made once per pattern and shared; each factor copies the
// symbolic factor and refactorizes it numerically at every sample.
#include "tvsolve/backends/suitesparse.hpp"

#include "suitesparse_common.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

using suitesparse::Common;
using suitesparse::Long;
using suitesparse::LongCsc;

// What a pattern gives: A's structure, and the symbolic factor of A Aᵀ.
struct CholmodSymbolic final : PatternAnalysis {
  bool wide = true;
  LongCsc A;           // J (wide), or Jᵀ (tall)
  SparseRowView rows;  // tall: where each entry of Jᵀ is among J's values
  mutable Common common;
  cholmod_factor* L = nullptr;  // symbolic: read, copied, never factorized
  ~CholmodSymbolic() override {
    if (L) cholmod_l_free_factor(&L, common.get());
  }
};

class CholmodNormalFactor final : public NormalFactor {
 public:
  ~CholmodNormalFactor() override {
    if (L_) cholmod_l_free_factor(&L_, c_.get());
    if (X_) cholmod_l_free_dense(&X_, c_.get());
    if (Y_) cholmod_l_free_dense(&Y_, c_.get());
    if (E_) cholmod_l_free_dense(&E_, c_.get());
  }

  std::string analysis_key() const override { return "cholmod-normal-factor"; }

  std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern& p) override {
    auto a = std::make_shared<CholmodSymbolic>();
    a->wide = p.rows() <= p.cols();
    if (a->wide) {
      a->A = LongCsc(p.rows(), p.cols(), p.column_starts().data(), p.row_indices().data(),
                     p.row_indices().size());
    } else {
      a->rows = SparseRowView(p);
      a->A = LongCsc(p.cols(), p.rows(), a->rows.row_starts().data(),
                     a->rows.column_indices().data(), a->rows.column_indices().size());
    }
    cholmod_sparse A = a->A.view(nullptr);
    a->L = cholmod_l_analyze(&A, a->common.get());
    if (!a->L)
      suitesparse::throw_failure(a->common->status,
                                 "cholmod: the analysis of J J^T for a " + p.describe() + " J");
    return a;
  }

  void adopt(const SparsityPattern&, const std::shared_ptr<const PatternAnalysis>& analysis) override {
    symbolic_ = std::static_pointer_cast<const CholmodSymbolic>(analysis);
    if (L_) cholmod_l_free_factor(&L_, c_.get());
    L_ = cholmod_l_copy_factor(symbolic_->L, c_.get());
    if (!L_) suitesparse::throw_failure(c_->status, "cholmod: copying the symbolic factor");
    if (!symbolic_->wide) transposed_.resize(symbolic_->A.indices.size());
  }

  FactorStatus factorize(const Eigen::SparseMatrix<double>& J, double beta) override {
    message_.clear();
    if (!symbolic_) throw std::logic_error("cholmod: factorize before analyze");
    const double* values = J.valuePtr();
    if (!symbolic_->wide) {
      symbolic_->rows.transpose_values(J, transposed_.data());
      values = transposed_.data();
    }
    cholmod_sparse A = symbolic_->A.view(values);
    double shift[2] = {beta, 0.0};
    const int ok = cholmod_l_factorize_p(&A, shift, nullptr, 0, L_, c_.get());
    if (c_->status == CHOLMOD_NOT_POSDEF || (ok && L_->minor < L_->n)) {
      message_ = std::string("the normal matrix ") + (symbolic_->wide ? "J J^T" : "J^T J") +
                 " is not positive definite (at column " + std::to_string(L_->minor) + " of " +
                 std::to_string(L_->n) + "): J lacks full " + (symbolic_->wide ? "row" : "column") +
                 " rank";
      return FactorStatus::Singular;
    }
    if (!ok || c_->status < CHOLMOD_OK) {
      message_ = "CHOLMOD's numeric factorization of " +
                 std::string(symbolic_->wide ? "J J^T" : "J^T J") + " (" + std::to_string(L_->n) +
                 " x " + std::to_string(L_->n) + ") failed: " + suitesparse::status_text(c_->status);
      return suitesparse::failure_status(c_->status);
    }
    rcond_ = cholmod_l_rcond(L_, c_.get());
    return FactorStatus::Ok;
  }

  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> y) override {
    cholmod_dense B = suitesparse::dense_view(b.data(), b.size());
    if (!cholmod_l_solve2(CHOLMOD_A, L_, &B, nullptr, &X_, nullptr, &Y_, &E_, c_.get()))
      suitesparse::throw_failure(c_->status, "cholmod: the solve");
    y = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(X_->x), y.size());
  }

  double rcond() const override { return rcond_; }
  const std::string& message() const override { return message_; }

 private:
  Common c_;
  std::shared_ptr<const CholmodSymbolic> symbolic_;
  cholmod_factor* L_ = nullptr;
  cholmod_dense *X_ = nullptr, *Y_ = nullptr, *E_ = nullptr;  // kept between solves
  std::vector<double> transposed_;  // tall: the values of Jᵀ
  double rcond_ = 0.0;
  std::string message_;
};

}  // namespace

std::unique_ptr<NormalFactor> make_cholmod_normal_factor() {
  return std::make_unique<CholmodNormalFactor>();
}

}  // namespace tvsolve
