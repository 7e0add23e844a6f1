// Adapter for large linear time-varying systems f(x, t) = P(t) x − q(t) whose
// P has a fixed sparsity pattern: the sparse counterpart of LinearProblem.
//
// Derive and give the pattern of P, the values of P(t) and Ṗ(t) on it, q(t)
// and q̇(t); the adapter forms f = P x − q, J_f_x = P and f_t = Ṗ x − q̇ with
// row-parallel products (sparse_products.hpp). Nothing it holds is dense
// beyond vectors: per run, the row structure of the pattern, Ṗ on the same
// pattern, one n-vector of scratch, and what the derived problem's make_scratch() makes.
#pragma once

#include "tvsolve/problem.hpp"
#include "tvsolve/sparse_products.hpp"

namespace tvsolve {

// What the adapter has at hand when it asks for q(t) or q̇(t), for problems
// built from a known solution x*(t) (q = P x*, q̇ = Ṗ x* + P ẋ*).
struct SparseLinearTerms {
  const Eigen::SparseMatrix<double>& P;      // P(t)
  const Eigen::SparseMatrix<double>* P_dot;  // Ṗ(t); set only when q̇ is asked for
  const SparseRowView& rows;                 // parallel products with P or Ṗ
  Eigen::VectorXd& scratch;                  // n entries, free to use
  ProblemWorkspace* own;                     // the derived problem's make_scratch(); may be null
};

class SparseLinearProblem : public Problem {
 public:
  // Throws std::invalid_argument unless m, n > 0.
  SparseLinearProblem(int m, int n);

  int rows() const override { return m_; }
  int cols() const override { return n_; }
  JacobianStorage storage() const override { return JacobianStorage::Sparse; }

  // The pattern of P, compressed; the values are not read.
  Eigen::SparseMatrix<double> jacobian_pattern() const override = 0;
  // Per-run scratch of the derived problem: the dense matrices it forms P(t) and q(t) in, so
  // that no sample allocates. Made once per run beside the adapter's own and handed to the
  // four calls below (`scratch`, terms.own); nullptr (the default): none needed.
  virtual std::unique_ptr<ProblemWorkspace> make_scratch() const { return nullptr; }

  // Writes P(t) (resp. Ṗ(t)) into the values of `out`, which has the pattern;
  // only out.valuePtr() may change.
  virtual void P_values(double t, ProblemWorkspace* scratch, Eigen::SparseMatrix<double>& out) const = 0;
  virtual void P_dot_values(double t, ProblemWorkspace* scratch,
                            Eigen::SparseMatrix<double>& out) const = 0;
  virtual void q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const = 0;
  virtual void q_dot(double t, const SparseLinearTerms& terms,
                     Eigen::Ref<Eigen::VectorXd> out) const = 0;

  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;

 private:
  int m_, n_;
};

}  // namespace tvsolve
