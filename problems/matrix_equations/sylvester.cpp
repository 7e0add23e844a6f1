// sylvester: A(t) X + X B(t) = C(t), X m x n, x = vec(X), P = I_n ⊗ A + Bᵀ ⊗ I_m, with
// C = A X* + X* B for a chosen X*(t) (include/tvsolve/problems/matrix_equations.hpp).
#include "tvsolve/problems/matrix_equations.hpp"

#include "../sparse/sizing.hpp"
#include "rotation.hpp"

#include "tvsolve/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tvsolve {

using matrix_equations::moved;
using matrix_equations::SmoothRotation;

namespace {

enum Stream : std::uint64_t { kSA = 1, kKA, kSB, kKB, kWA, kWA2, kWB, kWB2, kX0, kX1, kX2, kSpeeds, kDA, kDB };

const SylvesterOptions& checked(const SylvesterOptions& o) {
  std::string why;
  if (!SylvesterOptions::settings().valid(o, &why)) throw std::invalid_argument(why);
  const double m = static_cast<double>(o.m), n = static_cast<double>(o.n);
  sparse_problems::check_size("sylvester", "m = " + std::to_string(o.m) + ", n = " + std::to_string(o.n),
                              m * n, m * n, m * n * (m + n - 1));
  return o;
}

// S + K: S symmetric with eigenvalues in [1, 2], K skew with ‖K‖₂ ≤ ‖K‖_F = 1.
Eigen::MatrixXd positive_part_plus_skew(std::uint64_t seed, std::uint64_t s_stream,
                                        std::uint64_t k_stream, std::uint64_t d_stream, int n) {
  const Eigen::MatrixXd O = matrix_equations::orthogonal(seed, s_stream, n);
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = 1.0 + counter_uniform(seed, d_stream, i);
  const Eigen::MatrixXd G = matrix_equations::gaussian(seed, k_stream, n, n);
  Eigen::MatrixXd K = G - G.transpose();
  if (K.norm() > 0) K /= K.norm();
  return O * d.asDiagonal() * O.transpose() + K;
}

}  // namespace

const OptionsSchema<SylvesterOptions>& SylvesterOptions::settings() {
  static const OptionsSchema<SylvesterOptions> schema =
      OptionsSchema<SylvesterOptions>("sylvester")
          .integer("m", &SylvesterOptions::m, "rows of X (A is m x m)", Range::at_least(1))
          .integer("n", &SylvesterOptions::n, "columns of X (B is n x n)", Range::at_least(1))
          .integer("seed", &SylvesterOptions::seed, "seed of A, B and X*", Range::at_least(0));
  return schema;
}

SylvesterProblem::SylvesterProblem(const SylvesterOptions& options)
    : MatrixEquationProblem(static_cast<int>(checked(options).m * options.n),
                          static_cast<int>(options.m * options.n)),
      options_(options),
      m_(static_cast<int>(options.m)),
      n_(static_cast<int>(options.n)) {
  const std::uint64_t seed = options_.seed;
  A0_ = positive_part_plus_skew(seed, kSA, kKA, kDA, m_);
  B0_ = positive_part_plus_skew(seed, kSB, kKB, kDB, n_);
  rot_a_ = std::make_unique<SmoothRotation>(seed, kWA, m_);
  rot_b_ = std::make_unique<SmoothRotation>(seed, kWB, n_);
  X0_ = matrix_equations::gaussian(seed, kX0, m_, n_);
  X1_ = matrix_equations::gaussian(seed, kX1, m_, n_);
  X2_ = matrix_equations::gaussian(seed, kX2, m_, n_);
  w1_ = 0.5 + counter_uniform(seed, kSpeeds, 0);
  w2_ = 0.5 + counter_uniform(seed, kSpeeds, 1);
}

SylvesterProblem::~SylvesterProblem() = default;

std::string SylvesterProblem::name() const {
  return "sylvester (X " + std::to_string(m_) + " x " + std::to_string(n_) + ")";
}

// Column a + m b (unknown X_ab) meets rows (i, b) through A X, with A(i, a), and
// rows (a, j) through X B, with B(b, j): rows a + m j for j < b, then the block
// m b … m b + m − 1, then a + m j for j > b, in that (ascending) order.
template <class Value>
static void for_each_entry(int m, int n, Value value) {
  long k = 0;
  for (long b = 0; b < n; ++b)
    for (long a = 0; a < m; ++a) {
      const long col = a + m * b;
      for (long j = 0; j < b; ++j) value(k++, col, a + m * j, 'B', b, j);
      for (long i = 0; i < m; ++i) value(k++, col, i + m * b, i == a ? 'D' : 'A', i, a);
      for (long j = b + 1; j < n; ++j) value(k++, col, a + m * j, 'B', b, j);
    }
}

Eigen::SparseMatrix<double> SylvesterProblem::jacobian_pattern() const {
  const long N = static_cast<long>(m_) * n_, per = m_ + n_ - 1;
  Eigen::SparseMatrix<double> P(static_cast<int>(N), static_cast<int>(N));
  P.resizeNonZeros(static_cast<Eigen::Index>(N * per));
  int* outer = P.outerIndexPtr();
  int* inner = P.innerIndexPtr();
  for (long col = 0; col <= N; ++col) outer[col] = static_cast<int>(col * per);
  for_each_entry(m_, n_, [&](long k, long, long row, char, long, long) { inner[k] = static_cast<int>(row); });
  std::fill(P.valuePtr(), P.valuePtr() + N * per, 0.0);
  return P;
}

void SylvesterProblem::fill(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            Eigen::SparseMatrix<double>& out) const {
  double* values = out.valuePtr();
  for_each_entry(m_, n_, [&](long k, long col, long, char kind, long p, long r) {
    // 'A': A(p, r); 'B': B(p, r); 'D': the diagonal, A(a, a) + B(b, b).
    const long a = col % m_, b = col / m_;
    values[k] = kind == 'A' ? A(p, r) : kind == 'B' ? B(p, r) : A(a, a) + B(b, b);
  });
}

struct SylvesterProblem::Scratch final : ProblemWorkspace {
  Scratch(int m, int n) : A(m, m), B(n, n), move_a(m, m), move_b(n, n) {}
  Eigen::MatrixXd A, B;
  matrix_equations::MoveScratch move_a, move_b;
};

std::unique_ptr<ProblemWorkspace> SylvesterProblem::make_scratch() const {
  return std::make_unique<Scratch>(m_, n_);
}

void SylvesterProblem::P_values(double t, ProblemWorkspace* scratch,
                                Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  matrix_equations::moved_into(*rot_a_, A0_, *rot_a_, t, false, s.move_a, s.A);
  matrix_equations::moved_into(*rot_b_, B0_, *rot_b_, t, false, s.move_b, s.B);
  fill(s.A, s.B, out);
}

void SylvesterProblem::P_dot_values(double t, ProblemWorkspace* scratch,
                                    Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  matrix_equations::moved_into(*rot_a_, A0_, *rot_a_, t, true, s.move_a, s.A);
  matrix_equations::moved_into(*rot_b_, B0_, *rot_b_, t, true, s.move_b, s.B);
  fill(s.A, s.B, out);
}

// C = A X* + X* B is P x*, and Ċ = Ṗ x* + P ẋ*.
void SylvesterProblem::q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const {
  exact_into(t, false, terms.scratch);
  terms.rows.multiply(terms.P, terms.scratch, out);
}

void SylvesterProblem::q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const {
  exact_into(t, false, terms.scratch);
  terms.rows.multiply(*terms.P_dot, terms.scratch, out);
  exact_into(t, true, terms.scratch);
  terms.rows.multiply_add(terms.P, terms.scratch, out);
}

void SylvesterProblem::exact_into(double t, bool derivative, Eigen::Ref<Eigen::VectorXd> out) const {
  Eigen::Map<Eigen::MatrixXd> X(out.data(), m_, n_);
  if (derivative)
    X = w1_ * std::cos(w1_ * t) * X1_ - w2_ * std::sin(w2_ * t) * X2_;
  else
    X = X0_ + std::sin(w1_ * t) * X1_ + std::cos(w2_ * t) * X2_;
}

Eigen::VectorXd SylvesterProblem::exact_solution(double t) const {
  Eigen::VectorXd x(cols());
  exact_into(t, false, x);
  return x;
}

Eigen::VectorXd SylvesterProblem::exact_solution_rate(double t) const {
  Eigen::VectorXd x(cols());
  exact_into(t, true, x);
  return x;
}

}  // namespace tvsolve
