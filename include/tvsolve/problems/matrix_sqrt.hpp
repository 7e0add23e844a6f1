// matrix-sqrt: the nonlinear matrix equation X² = A(t), A(t) symmetric positive definite,
// with x = vec(X) column-major (n² unknowns and equations):
//
//     f(x, t) = vec(X X − A(t)),   J = I ⊗ X + Xᵀ ⊗ I,   f_t = −vec(Ȧ(t)).
//
// J is stored sparse with a fixed pattern: column (p, q) of J, the derivative along E_pq, has
// X's column p in the rows (·, q) (from X E_pq) and X's row q in the rows (p, ·) (from E_pq X):
// 2n − 1 entries. The reference is the principal root X*(t) = A(t)^{1/2} (from A's
// eigendecomposition A = V D Vᵀ: X* = V D^{1/2} Vᵀ), and its derivative solves the Sylvester
// equation X* Ẋ + Ẋ X* = Ȧ: Ẋ = V [ (Vᵀ Ȧ V)_ij / (√d_i + √d_j) ] Vᵀ. Near X*, J is the
// Kronecker sum of X* with itself: symmetric positive definite, its eigenvalues √d_i + √d_j.
//
// A(t) = A0 + sin(ω1 t) A1 + cos(ω2 t) A2, A0 = U diag(s) Uᵀ with s in [1, 2] and A1, A2
// symmetric of spectral norm 1/4, so the eigenvalues of A(t) lie in [1/2, 5/2] at every t; the
// draws are counter-based (one seed, any platform).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/problem.hpp"

#include <cstdint>

namespace tvsolve {

class MatrixSquareRoot final : public Problem {
 public:
  // Throws std::invalid_argument unless 1 <= n <= 100 (n² unknowns, n²(2n − 1) entries of J).
  MatrixSquareRoot(int n, std::uint64_t seed);

  std::string name() const override;
  int rows() const override { return n_ * n_; }
  int cols() const override { return n_ * n_; }
  JacobianStorage storage() const override { return JacobianStorage::Sparse; }
  Eigen::SparseMatrix<double> jacobian_pattern() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  // vec(I): from X = I Newton's iterates commute with A and converge to the principal root.
  Eigen::VectorXd default_initial_state() const override;

  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override;  // vec(A(t)^{1/2})
  Eigen::VectorXd exact_derivative(double t) const;          // vec(Ẋ*), by the Sylvester equation

  int side() const { return n_; }
  void A(double t, Eigen::Ref<Eigen::MatrixXd> out) const;
  void A_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const;

 private:
  int n_;
  Eigen::MatrixXd A0_, A1_, A2_;
  double w_[2];
};

// matrix-sqrt in the registry with its settings (problems/register.cpp).
void register_matrix_sqrt(ProblemRegistry& registry);

}  // namespace tvsolve
