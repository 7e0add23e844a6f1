// What every sparse backend does around its own factorization, so that each
// backend holds only its method: refuse a non-finite J, answer a zero J with
// dx = 0, analyze each pattern once through the analysis cache and again
// when J's pattern changes, keep J for the solve (scaled by a power of two when
// its entries are near the ends of the doubles), check sizes, and fill dx
// with NaN when there is nothing to solve with. A backend of one's own (a
// distributed one, say) derives from it too (docs/extending.md, docs/sparse.md).
#pragma once

#include "tvsolve/pseudo_inverse.hpp"

#include <memory>
#include <string>

namespace tvsolve {

class SparseBackend : public PseudoInverse {
 public:
  // Takes the analysis of `pattern` from the cache (or makes it) unless it is
  // the pattern already in use; always forgets the previous solution that an
  // iterative backend would start from (a run starts here).
  void analyze(const Eigen::SparseMatrix<double>& pattern) final;
  // Checks J, re-analyzes on a changed pattern (message() says so), keeps J,
  // then calls factorize_values.
  FactorStatus factorize(const Eigen::SparseMatrix<double>& J) final;
  // A dense J (small checks, the conformance suite) is made sparse first: its
  // exact zeros drop out of the pattern.
  FactorStatus factorize(const Eigen::MatrixXd& J) final;
  SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                    Eigen::Ref<Eigen::VectorXd> dx) final;
  // rank_ as the backend set it after Ok or Singular (-1: unknown); 0 otherwise.
  int rank() const final;
  bool rank_revealing() const override { return false; }

  // Analyses this backend made itself (0 when every one came from the cache).
  long analyses() const { return analyses_; }

 protected:
  SparseBackend() = default;

  // The key of this backend's analyses in the cache: its name and every
  // setting an analysis depends on (and the shape rule, wide or tall).
  virtual std::string analysis_key() const { return name(); }
  // The analysis of a pattern, from the pattern alone. It is shared
  // read-only, so it must not point into this backend.
  virtual std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern& pattern) = 0;
  // Takes up an analysis, made here or by another backend with the same key.
  virtual void adopt(const SparsityPattern& pattern,
                     const std::shared_ptr<const PatternAnalysis>& analysis) = 0;
  // Forgets the previous solution (iterative backends); called by analyze().
  virtual void start_over() {}
  // J is compressed, finite, not all zero, of the adopted pattern; jacobian()
  // holds a copy. Sets rank_ where it knows it; returns Ok, Singular, or
  // NotConverged/Unsupported with message_ set.
  virtual FactorStatus factorize_values(const Eigen::SparseMatrix<double>& J) = 0;
  // dx = J⁺ r after an Ok factorization; sizes are checked.
  virtual SolveReport solve_factorized(const Eigen::Ref<const Eigen::VectorXd>& r,
                                       Eigen::Ref<Eigen::VectorXd> dx) = 0;

  // The last J given to factorize (its pattern, and its values times scale()).
  const Eigen::SparseMatrix<double>& jacobian() const { return J_; }
  const SparsityPattern& pattern() const { return *entry_.pattern; }
  // The power of two jacobian() holds J times (1 for ordinary entries); solve
  // multiplies dx by it, so only a setting in J's units (a damping) must follow it.
  double scale() const { return scale_; }

  int rank_ = 0;

 private:
  void take(const Eigen::SparseMatrix<double>& pattern);

  AnalysisCache::Entry entry_;       // the pattern in use and its analysis
  Eigen::SparseMatrix<double> J_;    // a copy of the last J
  Eigen::SparseMatrix<double> converted_;  // a dense or uncompressed J, made sparse and compressed
  bool zero_ = false;                // the last J was all zeros: J⁺ r = 0
  double scale_ = 1.0;               // a power of two: jacobian() = scale_ · J
  Eigen::VectorXd scaled_r_;         // r times a power of two, when its entries are extreme
  Eigen::Index rows_ = 0, cols_ = 0; // of the last J
  long analyses_ = 0;
};

}  // namespace tvsolve
