// The time-varying matrix equations of the zeroing-neural-network literature
// (docs/zoo.md), as sparse linear problems f = P(t) x − q(t) on the sparse
// seam: the unknown matrix X is x = vec(X), column-major (Lyapunov: its lower
// triangle, column by column), and P(t) is the Kronecker-structured map, so
// that large instances run on the sparse backends.
//
// matrix-inverse  A(t) X = I                  P = I ⊗ A
// pseudo-inverse  X A Aᵀ = Aᵀ (m ≤ n),        P = (A Aᵀ) ⊗ I_n
//                 Aᵀ A X = Aᵀ (m > n)         P = I_m ⊗ (Aᵀ A)
// sylvester       A(t) X + X B(t) = C(t)      P = I ⊗ A + Bᵀ ⊗ I
// lyapunov        A(t)ᵀ X + X A(t) = −Q(t)    P = the lower-triangle part of I ⊗ Aᵀ + Aᵀ ⊗ I
//
// The random families move fixed matrices by smooth rotations Q(t) (problems/
// matrix_equations/rotation.hpp), so the bounds each class states hold at every t.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/schema.hpp"
#include "tvsolve/sparse_linear_problem.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

namespace matrix_equations {
class SmoothRotation;
}

// What the four share beyond the sparse linear form: an exact solution x*(t) and its rate
// ẋ*(t), in closed form at every t (the property tests check f(x*, t) = 0 and f_t against both).
class MatrixEquationProblem : public SparseLinearProblem {
 public:
  using SparseLinearProblem::SparseLinearProblem;
  bool has_exact_solution() const final { return true; }
  virtual Eigen::VectorXd exact_solution_rate(double t) const = 0;
};

// ---------------------------------------------------------------- matrix-inverse
enum class InverseFamily { Zhang, Random };

struct MatrixInverseOptions {
  InverseFamily family = InverseFamily::Zhang;
  long n = 4;              // random: the order of A
  std::uint64_t seed = 1;  // random: of U, V, W and the speeds
  double cond = 10.0;      // random: the condition number of A(t), at every t
  static const OptionsSchema<MatrixInverseOptions>& settings();
};

// zhang: A(t) = [sin t, cos t; −cos t, sin t] (orthogonal: A⁻¹ = Aᵀ).
// random: A(t) = Q_L(t) U S Vᵀ Q_R(t)ᵀ with S = diag(cond^(i/(n−1))) and Q_L, Q_R
// smooth rotations, so σ(A(t)) = S and cond(A(t)) = cond exactly, at every t. Two
// rotations, not one: with A = Q(t) M0 alone, Ȧ Ẋ* + A Ẍ* = 0 and MNI's O(Δ²) term
// vanishes (as it does on zhang's, docs/zoo.md).
class MatrixInverseProblem final : public MatrixEquationProblem {
 public:
  // Throws std::invalid_argument on settings outside their ranges.
  explicit MatrixInverseProblem(const MatrixInverseOptions& options);
  ~MatrixInverseProblem() override;

  std::string name() const override;
  Eigen::SparseMatrix<double> jacobian_pattern() const override;
  std::unique_ptr<ProblemWorkspace> make_scratch() const override;
  void P_values(double t, ProblemWorkspace* scratch, Eigen::SparseMatrix<double>& out) const override;
  void P_dot_values(double t, ProblemWorkspace* scratch,
                    Eigen::SparseMatrix<double>& out) const override;
  void q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  void q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  Eigen::VectorXd exact_solution(double t) const override;  // vec(A(t)⁻¹)
  Eigen::VectorXd exact_solution_rate(double t) const override;      // vec(−A⁻¹ Ȧ A⁻¹)

  int order() const { return n_; }
  Eigen::MatrixXd A(double t) const;
  Eigen::MatrixXd A_dot(double t) const;

 private:
  struct Scratch;
  void A_into(double t, bool derivative, Scratch& s) const;  // A(t) or Ȧ(t) into s.A
  MatrixInverseOptions options_;
  int n_;
  std::unique_ptr<matrix_equations::SmoothRotation> left_, right_;  // random only
  Eigen::MatrixXd B_;     // W_Lᵀ U S Vᵀ W_R: A(t) = W_L R_L(t) B R_R(t)ᵀ W_Rᵀ
  Eigen::MatrixXd Binv_;  // W_Rᵀ V S⁻¹ Uᵀ W_L: A(t)⁻¹ = W_R R_R(t) Binv R_L(t)ᵀ W_Lᵀ
};

// ---------------------------------------------------------------- pseudo-inverse
struct PseudoInverseProblemOptions {
  long m = 2, n = 4;       // A(t) is m x n
  std::uint64_t seed = 1;
  double cond = 10.0;      // σ_max / σ_min of A(t), at every t
  static const OptionsSchema<PseudoInverseProblemOptions>& settings();
};

// A(t) = Q_m(t) U S Vᵀ Q_n(t)ᵀ, S the min(m, n) singular values cond^(i/(k−1)):
// full rank at every t, A⁺ = Q_n V S⁻¹ Uᵀ Q_mᵀ. X is n x m.
class PseudoInverseProblem final : public MatrixEquationProblem {
 public:
  explicit PseudoInverseProblem(const PseudoInverseProblemOptions& options);
  ~PseudoInverseProblem() override;

  std::string name() const override;
  Eigen::SparseMatrix<double> jacobian_pattern() const override;
  std::unique_ptr<ProblemWorkspace> make_scratch() const override;
  void P_values(double t, ProblemWorkspace* scratch, Eigen::SparseMatrix<double>& out) const override;
  void P_dot_values(double t, ProblemWorkspace* scratch,
                    Eigen::SparseMatrix<double>& out) const override;
  void q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  void q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  Eigen::VectorXd exact_solution(double t) const override;  // vec(A(t)⁺)
  Eigen::VectorXd exact_solution_rate(double t) const override;

  bool row_form() const { return m_ <= n_; }  // X A Aᵀ = Aᵀ; else Aᵀ A X = Aᵀ
  Eigen::MatrixXd A(double t) const;
  Eigen::MatrixXd A_dot(double t) const;

 private:
  struct Scratch;
  void gram_into(double t, bool derivative, Scratch& s) const;  // A Aᵀ or Aᵀ A, or its rate, into s.G
  void fill(const Eigen::MatrixXd& G, Eigen::SparseMatrix<double>& out) const;
  PseudoInverseProblemOptions options_;
  int m_, n_;
  std::unique_ptr<matrix_equations::SmoothRotation> left_, right_;
  Eigen::MatrixXd B_;     // W_mᵀ U S Vᵀ W_n: A = W_m R_m B R_nᵀ W_nᵀ
  Eigen::MatrixXd Bpinv_;  // B⁺
};

// ---------------------------------------------------------------- sylvester
struct SylvesterOptions {
  long m = 3, n = 2;  // X is m x n, A m x m, B n x n
  std::uint64_t seed = 1;
  static const OptionsSchema<SylvesterOptions>& settings();
};

// A(t) = Q_A(t) (S_A + K_A) Q_A(t)ᵀ, B likewise, with S symmetric, eigenvalues in
// [1, 2], and K skew, ‖K‖₂ ≤ 1: the symmetric parts of A and B are ≥ I, so that
// of P is ≥ 2 I and σ_min(P) ≥ 2, ‖P‖₂ ≤ 6. X*(t) = X0 + X1 sin ω1 t + X2 cos ω2 t,
// C = A X* + X* B.
class SylvesterProblem final : public MatrixEquationProblem {
 public:
  explicit SylvesterProblem(const SylvesterOptions& options);
  ~SylvesterProblem() override;

  std::string name() const override;
  Eigen::SparseMatrix<double> jacobian_pattern() const override;
  std::unique_ptr<ProblemWorkspace> make_scratch() const override;
  void P_values(double t, ProblemWorkspace* scratch, Eigen::SparseMatrix<double>& out) const override;
  void P_dot_values(double t, ProblemWorkspace* scratch,
                    Eigen::SparseMatrix<double>& out) const override;
  void q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  void q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  Eigen::VectorXd exact_solution(double t) const override;
  Eigen::VectorXd exact_solution_rate(double t) const override;

 private:
  struct Scratch;
  void fill(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::SparseMatrix<double>& out) const;
  void exact_into(double t, bool derivative, Eigen::Ref<Eigen::VectorXd> out) const;
  SylvesterOptions options_;
  int m_, n_;
  std::unique_ptr<matrix_equations::SmoothRotation> rot_a_, rot_b_;
  Eigen::MatrixXd A0_, B0_;  // in the rotated bases
  Eigen::MatrixXd X0_, X1_, X2_;
  double w1_, w2_;
};

// ---------------------------------------------------------------- lyapunov
struct LyapunovOptions {
  long n = 3;
  std::uint64_t seed = 1;
  static const OptionsSchema<LyapunovOptions>& settings();
};

// A(t) = Q_A(t) (−2 I − E + K) Q_A(t)ᵀ with E symmetric, ‖E‖₂ ≤ 1/4, and K skew,
// ‖K‖₂ ≤ 1/2 (stable: its symmetric part is ≤ −7/4 I); X*(t) = Q_X(t) X0 Q_X(t)ᵀ
// with X0 symmetric, eigenvalues in [1, 2]; Q = −(Aᵀ X* + X* A), which those
// bounds make positive definite (Q ≥ I). Unknowns and equations: the lower
// triangles of X and of the residual, n(n+1)/2 each.
class LyapunovProblem final : public MatrixEquationProblem {
 public:
  explicit LyapunovProblem(const LyapunovOptions& options);
  ~LyapunovProblem() override;

  std::string name() const override;
  Eigen::SparseMatrix<double> jacobian_pattern() const override;
  std::unique_ptr<ProblemWorkspace> make_scratch() const override;
  void P_values(double t, ProblemWorkspace* scratch, Eigen::SparseMatrix<double>& out) const override;
  void P_dot_values(double t, ProblemWorkspace* scratch,
                    Eigen::SparseMatrix<double>& out) const override;
  void q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  void q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const override;
  Eigen::VectorXd exact_solution(double t) const override;  // X*'s lower triangle
  Eigen::VectorXd exact_solution_rate(double t) const override;

  Eigen::MatrixXd A(double t) const;
  Eigen::MatrixXd Q(double t) const;  // −(Aᵀ X* + X* A)
  // The symmetric X whose lower triangle is x, and the lower triangle of a matrix.
  Eigen::MatrixXd unpack(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  Eigen::VectorXd pack(const Eigen::MatrixXd& X) const;

 private:
  struct Scratch;
  void fill(const Eigen::MatrixXd& A, Eigen::SparseMatrix<double>& out) const;
  void pack_into(const Eigen::MatrixXd& X, Eigen::Ref<Eigen::VectorXd> x) const;
  LyapunovOptions options_;
  int n_;
  std::vector<long> row_i_, row_j_;  // the (i, j) of each unknown of the lower triangle
  std::unique_ptr<matrix_equations::SmoothRotation> rot_a_, rot_x_;
  Eigen::MatrixXd A0_, X0_;  // in the rotated bases
};

// matrix-inverse, pseudo-inverse, sylvester, lyapunov.
void register_matrix_equation_problems(ProblemRegistry& registry);

}  // namespace tvsolve
