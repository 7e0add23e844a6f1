// The minimum-norm least-squares solve dx = J⁺ r, behind one small interface.
//
// Lifecycle (SUNDIALS' setup/solve split): analyze(pattern) once for sparse
// backends, factorize(J) at each step, then solve(r, dx) as often as needed.
// J⁺ is never formed as a matrix.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "tvsolve/problem.hpp"

#include <memory>
#include <string>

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
  bool IsValid(std::string* why) const;
};

enum class FactorStatus { Ok, NotFactorized, Singular, NonFinite, Unsupported, NotConverged };
const char* to_string(FactorStatus status);

// What one solve did. Direct backends report no iterations and converged,
// unless dx came out non-finite from a finite r (the solve overflowed).
struct SolveReport {
  int iterations = 0;              // iterations of an iterative solver
  double relative_residual = 0.0;  // achieved ‖r − J dx‖/‖r‖ where the solver measures it
  bool converged = true;           // false: the iteration stopped before its tolerance,
                                   // or dx is not finite: no usable dx either way
};

class PseudoInverse {
 public:
  virtual ~PseudoInverse() = default;

  virtual std::string name() const = 0;
  // True when solve() gives exactly J⁺ r (up to rounding); false for
  // regularized backends such as damped least squares.
  virtual bool exact() const { return true; }

  // Whether this backend can serve a Jacobian stored this way at this size;
  // asked once, when a run starts, so that a bad pair is an error before the
  // first sample. `why` gets one line when not.
  virtual bool accepts(JacobianStorage storage, Eigen::Index rows, Eigen::Index cols,
                       std::string* why) const;

  // Sparse backends analyze the fixed pattern once; dense ones ignore it.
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
  FactorStatus status() const { return status_; }
  // One line saying what happened in the last factorize (empty when nothing to say).
  const std::string& message() const { return message_; }

 protected:
  FactorStatus status_ = FactorStatus::NotFactorized;
  std::string message_;
};

}  // namespace tvsolve
