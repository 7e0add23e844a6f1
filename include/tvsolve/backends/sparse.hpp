// Sparse PseudoInverse backends that need Eigen alone (backends/sparse/):
// `cg`, conjugate gradients on the normal equations. The SuiteSparse
// backends (spqr, cholmod) are in backends/suitesparse.hpp; they provide the
// CHOLMOD factor that cg's `lagged` preconditioner keeps.
#pragma once

#include "tvsolve/backends/sparse_backend.hpp"
#include "tvsolve/plugins.hpp"

#include <functional>
#include <memory>
#include <string>

namespace tvsolve {

// A sparse Cholesky factorization of the normal matrix of J,
//   G = J Jᵀ + β I (m ≤ n)   or   G = Jᵀ J + β I (m > n),
// made from J without forming G. What `cholmod` solves with, and what cg's
// `lagged` preconditioner keeps from an earlier sample.
class NormalFactor {
 public:
  virtual ~NormalFactor() = default;
  // The analysis protocol of SparseBackend: a key, an analysis made from the
  // pattern alone and shared read-only, and taking one up.
  virtual std::string analysis_key() const = 0;
  virtual std::shared_ptr<const PatternAnalysis> make_analysis(const SparsityPattern& pattern) = 0;
  virtual void adopt(const SparsityPattern& pattern,
                     const std::shared_ptr<const PatternAnalysis>& analysis) = 0;
  // The analysis of J's pattern through `cache`; true when it was made here.
  bool analyze(const Eigen::SparseMatrix<double>& J, AnalysisCache& cache) {
    bool made = false;
    const AnalysisCache::Entry entry =
        cache.find_or_make(analysis_key(), J, [this, &made](const SparsityPattern& p) {
          made = true;
          return make_analysis(p);
        });
    adopt(*entry.pattern, entry.analysis);
    return made;
  }
  // Ok; Singular when G is not numerically positive definite (J lacks full
  // rank and β = 0), with message(). J has the analyzed pattern.
  virtual FactorStatus factorize(const Eigen::SparseMatrix<double>& J, double beta) = 0;
  // y = G⁻¹ b; b and y have min(m, n) entries.
  virtual void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> y) = 0;
  // (min diag L / max diag L)² of G = L Lᵀ: an estimate of 1/cond(G) that is
  // never below it, so a small value proves ill-conditioning and a large one
  // does not prove the opposite.
  virtual double rcond() const = 0;
  virtual const std::string& message() const = 0;
};
// Makes a NormalFactor; empty when none is compiled in.
using NormalFactorMaker = std::function<std::unique_ptr<NormalFactor>()>;

enum class CgPreconditioner { None, Jacobi, Lagged };

struct CgOptions {
  // Stop when ‖b − G y‖ ≤ tolerance · ‖b‖ for G y = b (b = r for m ≤ n,
  // b = Jᵀ r for m > n): relative to the right-hand side, Eigen's criterion
  // on its recurrence; the true residual (SolveReport::relative_residual)
  // must then be within 10 times the tolerance, or the solve has not converged.
  double tolerance = 1e-8;
  int max_iterations = 1000;  // per solve; beyond it the solve has not converged
  // m ≤ n: start from the last solves instead of zero — from Σ αᵢ yᵢ over the
  // last `history` of them, the α fitting the new r by their rᵢ in least squares
  // (tvsolve/solve_history.hpp), or (history = 0) from the previous y as it is.
  // m > n starts from zero (see CgBackend).
  bool warm_start = true;
  int history = 4;
  static constexpr int kMaxHistory = 64;
  CgPreconditioner preconditioner = CgPreconditioner::Jacobi;
  // Lagged: the factor of an earlier G is refreshed at the next sample once a
  // solve takes more than this many iterations, and at once when it fails.
  int refresh_iterations = 10;
  // The one declaration of cg's settings: the registry's schema, its factory's
  // reading and IsValid all come from it.
  static const OptionsSchema<CgOptions>& settings();
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};
const char* to_string(CgPreconditioner preconditioner);

// Conjugate gradients (Eigen's ConjugateGradient, on an operator that never
// forms G): for m ≤ n it solves J Jᵀ y = r and returns dx = Jᵀ y, which lies
// in range(Jᵀ) and so is the minimum-norm correction J⁺ r (a warm-started
// Krylov method on J dx = r would converge to the solution nearest its
// guess instead); for m > n it solves Jᵀ J dx = Jᵀ r, the least-squares
// solution; for m > n it starts from zero and without the Jacobi scaling,
// which keeps the iterate in range(Jᵀ), so that a rank-deficient J gets the
// minimum-norm least-squares step too. The products run in parallel and give
// the same bits on any number of threads.
class CgBackend : public SparseBackend {
 public:
  virtual const CgOptions& options() const = 0;
  // Factorizations of the lagged preconditioner so far (0 for none, jacobi).
  virtual long preconditioner_factorizations() const = 0;
  // Products with G so far (each a pass over J and one over its rows): one per
  // iteration, and per solve one for the initial and one for the true residual.
  virtual long operator_products() const = 0;
};

// Throws std::invalid_argument on invalid options, or for `lagged` without a
// factor maker ("not compiled in").
std::unique_ptr<CgBackend> make_cg_pseudo_inverse(const CgOptions& options = {},
                                                  NormalFactorMaker lagged_factor = {});

// Registers `cg`; `lagged_factor` is what its `lagged` preconditioner
// factorizes with (empty: the preconditioner is refused with why).
void register_sparse_backends(BackendRegistry& registry, NormalFactorMaker lagged_factor);

}  // namespace tvsolve
