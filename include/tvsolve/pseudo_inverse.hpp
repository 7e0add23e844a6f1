// The minimum-norm least-squares solve dx = J⁺ r, behind one small interface.
//
// Lifecycle (SUNDIALS' setup/solve split): analyze(pattern) once for sparse
// backends, factorize(J) at each step, then solve(r, dx) as often as needed.
// J⁺ is never formed as a matrix.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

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

enum class FactorStatus { Ok, NotFactorized, Singular, NonFinite, Unsupported };
const char* to_string(FactorStatus status);

class PseudoInverse {
 public:
  virtual ~PseudoInverse() = default;

  virtual std::string name() const = 0;
  // True when solve() gives exactly J⁺ r (up to rounding); false for
  // regularized backends such as damped least squares.
  virtual bool exact() const { return true; }

  // Sparse backends analyze the fixed pattern once; dense ones ignore it.
  virtual void analyze(const Eigen::SparseMatrix<double>& pattern);
  virtual FactorStatus factorize(const Eigen::MatrixXd& J) = 0;
  // Dense backends refuse a sparse J (Unsupported) unless they override this.
  virtual FactorStatus factorize(const Eigen::SparseMatrix<double>& J);
  // dx = J⁺ r for the last factorized J. dx must have size cols(J).
  virtual void solve(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::VectorXd> dx) = 0;

  // Numerical rank of the last factorized J.
  virtual int rank() const = 0;
  FactorStatus status() const { return status_; }
  // One line saying what happened in the last factorize (empty when nothing to say).
  const std::string& message() const { return message_; }

 protected:
  FactorStatus status_ = FactorStatus::NotFactorized;
  std::string message_;
};

}  // namespace tvsolve
