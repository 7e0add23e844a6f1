// pseudo-inverse: the Moore–Penrose inverse X = A(t)⁺ of a full-rank m x n A(t), as the
// ZNN literature writes it (docs/zoo.md): X A Aᵀ = Aᵀ for full row rank (m ≤ n), where
// A⁺ = Aᵀ (A Aᵀ)⁻¹, and Aᵀ A X = Aᵀ for full column rank (m > n), where A⁺ = (Aᵀ A)⁻¹ Aᵀ.
// X is n x m, x = vec(X): P = (A Aᵀ) ⊗ I_n, or I_m ⊗ (Aᵀ A); both symmetric positive definite.
#include "tvsolve/problems/matrix_equations.hpp"

#include "../sparse/sizing.hpp"
#include "rotation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tvsolve {

using matrix_equations::moved;
using matrix_equations::SmoothRotation;

namespace {

enum Stream : std::uint64_t { kU = 1, kV = 2, kWm = 3, kWn = 5 };  // kW + 1: the speeds

const PseudoInverseProblemOptions& checked(const PseudoInverseProblemOptions& o) {
  std::string why;
  if (!PseudoInverseProblemOptions::settings().valid(o, &why)) throw std::invalid_argument(why);
  const double m = static_cast<double>(o.m), n = static_cast<double>(o.n);
  sparse_problems::check_size("pseudo-inverse",
                              "m = " + std::to_string(o.m) + ", n = " + std::to_string(o.n), m * n,
                              m * n, m * n * std::min(m, n));
  return o;
}

}  // namespace

const OptionsSchema<PseudoInverseProblemOptions>& PseudoInverseProblemOptions::settings() {
  static const OptionsSchema<PseudoInverseProblemOptions> schema =
      OptionsSchema<PseudoInverseProblemOptions>("pseudo-inverse")
          .integer("m", &PseudoInverseProblemOptions::m,
                   "rows of A (m <= n: X A A^T = A^T; m > n: A^T A X = A^T)", Range::at_least(1))
          .integer("n", &PseudoInverseProblemOptions::n, "columns of A (m n unknowns)",
                   Range::at_least(1))
          .integer("seed", &PseudoInverseProblemOptions::seed, "seed of A", Range::at_least(0))
          .real("cond", &PseudoInverseProblemOptions::cond,
                "sigma_max / sigma_min of A(t), the same at every t", Range::closed(1, 1e6));
  return schema;
}

PseudoInverseProblem::PseudoInverseProblem(const PseudoInverseProblemOptions& options)
    : MatrixEquationProblem(static_cast<int>(checked(options).m * options.n),
                          static_cast<int>(options.m * options.n)),
      options_(options),
      m_(static_cast<int>(options.m)),
      n_(static_cast<int>(options.n)) {
  const std::uint64_t seed = options_.seed;
  const int k = std::min(m_, n_);
  Eigen::VectorXd s(k);
  for (int i = 0; i < k; ++i) s[i] = k == 1 ? 1.0 : std::pow(options_.cond, static_cast<double>(i) / (k - 1));
  const Eigen::MatrixXd U = matrix_equations::orthogonal(seed, kU, m_).leftCols(k);
  const Eigen::MatrixXd V = matrix_equations::orthogonal(seed, kV, n_).leftCols(k);
  left_ = std::make_unique<SmoothRotation>(seed, kWm, m_);
  right_ = std::make_unique<SmoothRotation>(seed, kWn, n_);
  B_ = left_->W().transpose() * U * s.asDiagonal() * V.transpose() * right_->W();
  Bpinv_ = right_->W().transpose() * V * s.cwiseInverse().asDiagonal() * U.transpose() * left_->W();
}

PseudoInverseProblem::~PseudoInverseProblem() = default;

std::string PseudoInverseProblem::name() const {
  TextStream text;
  text << "pseudo-inverse (" << m_ << " x " << n_ << (row_form() ? ", X A A^T = A^T" : ", A^T A X = A^T")
       << ", cond " << options_.cond << ")";
  return text.str();
}

struct PseudoInverseProblem::Scratch final : ProblemWorkspace {
  Scratch(int m, int n)
      : a(m, n), d(m, n), G(std::min(m, n), std::min(m, n)), half(G.rows(), G.cols()), move(m, n) {}
  Eigen::MatrixXd a, d, G, half;  // A, Ȧ, the Gram matrix or its rate, half of the rate
  matrix_equations::MoveScratch move;
};

Eigen::MatrixXd PseudoInverseProblem::A(double t) const { return moved(*left_, B_, *right_, t, false); }
Eigen::MatrixXd PseudoInverseProblem::A_dot(double t) const { return moved(*left_, B_, *right_, t, true); }

std::unique_ptr<ProblemWorkspace> PseudoInverseProblem::make_scratch() const {
  return std::make_unique<Scratch>(m_, n_);
}

void PseudoInverseProblem::gram_into(double t, bool derivative, Scratch& s) const {
  const auto& a = s.a;
  matrix_equations::moved_into(*left_, B_, *right_, t, false, s.move, s.a);
  if (!derivative) {
    if (row_form())
      s.G.noalias() = a * a.transpose();
    else
      s.G.noalias() = a.transpose() * a;
    return;
  }
  matrix_equations::moved_into(*left_, B_, *right_, t, true, s.move, s.d);
  if (row_form())
    s.half.noalias() = s.d * a.transpose();
  else
    s.half.noalias() = s.d.transpose() * a;
  s.G = s.half + s.half.transpose();
}

// Row form: (X G)_{ij} = Σ_k X_ik G_kj, so column a + n b holds G(b, j) in rows a + n j.
// Column form: (G X)_{ij} = Σ_k G_ik X_kj, so column a + n b holds G(:, a) in rows n b ….
Eigen::SparseMatrix<double> PseudoInverseProblem::jacobian_pattern() const {
  const long n = n_, N = static_cast<long>(m_) * n, per = std::min(m_, n_);
  Eigen::SparseMatrix<double> P(static_cast<int>(N), static_cast<int>(N));
  P.resizeNonZeros(static_cast<Eigen::Index>(N * per));
  int* outer = P.outerIndexPtr();
  int* inner = P.innerIndexPtr();
  for (long col = 0; col < N; ++col) {
    outer[col] = static_cast<int>(col * per);
    const long a = col % n, b = col / n;
    for (long r = 0; r < per; ++r)
      inner[col * per + r] = static_cast<int>(row_form() ? a + n * r : n * b + r);
  }
  outer[N] = static_cast<int>(N * per);
  std::fill(P.valuePtr(), P.valuePtr() + N * per, 0.0);
  return P;
}

void PseudoInverseProblem::fill(const Eigen::MatrixXd& G, Eigen::SparseMatrix<double>& out) const {
  const long n = n_, N = static_cast<long>(m_) * n, per = std::min(m_, n_);
  double* values = out.valuePtr();
  for (long col = 0; col < N; ++col) {
    const long a = col % n, b = col / n;
    // G is symmetric: row b of G is its column b, contiguous.
    const double* source = row_form() ? G.col(b).data() : G.col(a).data();
    std::memcpy(values + col * per, source, sizeof(double) * static_cast<size_t>(per));
  }
}

void PseudoInverseProblem::P_values(double t, ProblemWorkspace* scratch,
                                    Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  gram_into(t, false, s);
  fill(s.G, out);
}

void PseudoInverseProblem::P_dot_values(double t, ProblemWorkspace* scratch,
                                        Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  gram_into(t, true, s);
  fill(s.G, out);
}

// vec(Aᵀ), and its rate: A's entries in row order.
void PseudoInverseProblem::q(double t, const SparseLinearTerms& terms,
                             Eigen::Ref<Eigen::VectorXd> out) const {
  auto& s = static_cast<Scratch&>(*terms.own);
  matrix_equations::moved_into(*left_, B_, *right_, t, false, s.move, s.a);
  Eigen::Map<Eigen::MatrixXd>(out.data(), n_, m_) = s.a.transpose();
}

void PseudoInverseProblem::q_dot(double t, const SparseLinearTerms& terms,
                                 Eigen::Ref<Eigen::VectorXd> out) const {
  auto& s = static_cast<Scratch&>(*terms.own);
  matrix_equations::moved_into(*left_, B_, *right_, t, true, s.move, s.d);
  Eigen::Map<Eigen::MatrixXd>(out.data(), n_, m_) = s.d.transpose();
}

Eigen::VectorXd PseudoInverseProblem::exact_solution(double t) const {
  return moved(*right_, Bpinv_, *left_, t, false).reshaped();  // Q_n (M0⁺) Q_mᵀ
}

Eigen::VectorXd PseudoInverseProblem::exact_solution_rate(double t) const {
  return moved(*right_, Bpinv_, *left_, t, true).reshaped();
}

}  // namespace tvsolve
