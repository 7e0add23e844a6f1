// The minimum-norm least-squares solve dx = J⁺ r, behind one small interface.
//
// Lifecycle (SUNDIALS' setup/solve split): analyze(pattern) once for sparse
// backends, factorize(J) at each step, then solve(r, dx) as often as needed.
// J⁺ is never formed as a matrix.
//
// Iterative backends (iterative() == true) solve to a tolerance relative to
// ‖r‖ and start from their own previous solution: the initial guess is theirs
// to keep, not the caller's to pass, because it lives in whatever space the
// method iterates in (for cg, y of J Jᵀ y = r, with dx = Jᵀ y), and a
// stepper's consecutive solves are the consecutive samples of one run.
// reset (analyze) and a failed solve forget it. SolveReport says how far the
// iteration got (docs/sparse.md).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "tvsolve/problem.hpp"
#include "tvsolve/schema.hpp"
#include "tvsolve/sparse_pattern.hpp"

#include <map>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace tvsolve {

struct PseudoInverseOptions {
  // Singular values below rank_tolerance · σ_max count as zero; a negative
  // value means max(m, n) · machine epsilon.
  double rank_tolerance = -1.0;
  // Damped least squares only: dx = Jᵀ (J Jᵀ + λ² I)⁻¹ r.
  double damping = 1e-3;
  // Normal-equations Cholesky only: above this estimated condition number of
  // J (not of J Jᵀ) the fast path hands over to the default backend.
  double max_condition = 1e4;
  // The settings of these fields, each declared once (key, range, help): all
  // of them, or the ones a backend reads (`keys`, from rank_tolerance,
  // damping, max_condition): cod and svd take rank_tolerance; cholesky adds
  // max_condition, dls damping. IsValid checks the fields by all of them.
  static const OptionsSchema<PseudoInverseOptions>& settings();
  static OptionsSchema<PseudoInverseOptions> settings(const std::vector<std::string>& keys);
  bool IsValid(std::string* why) const { return settings().valid(*this, why); }
};

// OutOfMemory: the factorization's memory could not be had (SuiteSparse's out-of-memory
// status, PETSc's PETSC_ERR_MEM); message() names what ran out.
enum class FactorStatus { Ok, NotFactorized, Singular, NonFinite, Unsupported, NotConverged, OutOfMemory };
const char* to_string(FactorStatus status);

// Memory that could not be had, naming what it was for ("spqr: the symbolic analysis of a
// 10^7 x 2·10^7 J"). A std::bad_alloc, so that whatever catches those catches this too; the
// driver makes either a run's status (RunStatus::OutOfMemory), and the tool exit code 8.
class OutOfMemory : public std::bad_alloc {
 public:
  explicit OutOfMemory(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string what_;
};

// What one solve did. Direct backends report no iterations and converged,
// unless dx came out non-finite from a finite r (the solve overflowed).
struct SolveReport {
  int iterations = 0;              // iterations of an iterative solver
  // The residual the solver achieved, relative to ‖r‖, in the system it
  // solves (cg: ‖r − J Jᵀ y‖ / ‖r‖); 0 where a direct solver does not measure it.
  double relative_residual = 0.0;
  bool converged = true;           // false: the iteration stopped before its tolerance,
                                   // or dx is not finite: no usable dx either way
};

class PseudoInverse {
 public:
  virtual ~PseudoInverse() = default;

  virtual std::string name() const = 0;
  // True when solve() gives exactly J⁺ r (up to rounding, or up to the
  // tolerance of an iterative backend); false for regularized backends such
  // as damped least squares.
  virtual bool exact() const { return true; }
  // True when the backend finds the numerical rank and so returns J⁺ r for
  // rank-deficient J too (the dense backends). False: it assumes full row
  // rank (m ≤ n) or full column rank (m > n), and a J without it is reported
  // — factorize returns Singular, or the iteration does not converge — never
  // answered with a wrong step it calls right.
  virtual bool rank_revealing() const { return true; }
  // True when solve() iterates to a tolerance (see the top of this file).
  virtual bool iterative() const { return false; }

  // Whether this backend can serve a Jacobian stored this way at this size;
  // asked once, when a run starts, so that a bad pair is an error before the
  // first sample. `why` gets one line when not.
  virtual bool accepts(JacobianStorage storage, Eigen::Index rows, Eigen::Index cols,
                       std::string* why) const;

  // True when the backend solves the global J⁺ r of a distributed problem
  // (distribution.hpp) with each rank's blocks in and out (the petsc backend).
  // The others serve a problem whole in one process, or spread over one rank.
  virtual bool distributed() const { return false; }
  // Told at each reset, before analyze: the problem's distribution, or nullptr.
  // The local pattern and J then have the layout's ghost columns after the
  // rank's own, r is the rank's rows and dx its unknowns. Collective calls of
  // a distributed backend (analyze, factorize, solve) return the same status
  // on every rank.
  virtual void set_distribution(const Distribution* /*distribution*/) {}

  // Sparse backends analyze the fixed pattern once; dense ones ignore it.
  // A pattern already analyzed (by this backend, or by one sharing its
  // AnalysisCache) is not analyzed again.
  virtual void analyze(const Eigen::SparseMatrix<double>& pattern);
  // Each storage's factorization; the default refuses it (Unsupported).
  virtual FactorStatus factorize(const Eigen::MatrixXd& J);
  virtual FactorStatus factorize(const Eigen::SparseMatrix<double>& J);
  // dx = J⁺ r for the last factorized J. dx must have size cols(J).
  virtual SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                            Eigen::Ref<Eigen::VectorXd> dx) = 0;

  // Numerical rank of the last factorized J; -1 where the backend does not
  // know it (iterative solvers).
  virtual int rank() const { return -1; }

  // What the backend carries from one solve to the next (an iterative
  // backend's warm start), as named vectors, so that a checkpoint continues a
  // run bit for bit. restore_state comes after analyze() (the run's reset) and
  // throws std::invalid_argument on a part of the wrong size. Default: none.
  virtual void save_state(std::map<std::string, Eigen::VectorXd>& /*parts*/) const {}
  virtual void restore_state(const std::map<std::string, Eigen::VectorXd>& /*parts*/) {}
  FactorStatus status() const { return status_; }
  // One line saying what happened in the last factorize (empty when nothing to say).
  const std::string& message() const { return message_; }

  // Pattern analyses go through this cache; backends given the same one (all
  // those one Plugins::backend maker makes) share them. Without one, a
  // backend makes its own on first use (it keeps two analyses).
  void share_analyses(std::shared_ptr<AnalysisCache> cache) { cache_ = std::move(cache); }
  AnalysisCache& analysis_cache();

 protected:
  FactorStatus status_ = FactorStatus::NotFactorized;
  std::string message_;

 private:
  std::shared_ptr<AnalysisCache> cache_;
};

}  // namespace tvsolve
