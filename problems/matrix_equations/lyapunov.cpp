// lyapunov: A(t)ᵀ X + X A(t) = −Q(t) for symmetric X, A stable. The unknowns are X's
// lower triangle and the equations the residual's (symmetric too), column by column:
// x = vech(X), f = vech(Aᵀ X + X A + Q), n(n+1)/2 of each, with Q = −(Aᵀ X* + X* A)
// for a chosen X*(t) (include/tvsolve/problems/matrix_equations.hpp).
#include "tvsolve/problems/matrix_equations.hpp"

#include "../sparse/sizing.hpp"
#include "rotation.hpp"

#include "tvsolve/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace tvsolve {

using matrix_equations::moved;
using matrix_equations::SmoothRotation;

namespace {

enum Stream : std::uint64_t { kE = 1, kK, kWA, kWA2, kWX, kWX2, kOX, kDX };

const LyapunovOptions& checked(const LyapunovOptions& o) {
  std::string why;
  if (!LyapunovOptions::settings().valid(o, &why)) throw std::invalid_argument(why);
  const double n = static_cast<double>(o.n), N = n * (n + 1) / 2;
  sparse_problems::check_size("lyapunov", "n = " + std::to_string(o.n), N, N, N * 4 * n);
  return o;
}

int triangle(long n) { return static_cast<int>(n * (n + 1) / 2); }

// vech's index of (i, j), i >= j.
long index_of(long n, long i, long j) { return j * n - j * (j - 1) / 2 + (i - j); }

// The (i, j), i >= j, of each vech index.
struct Coordinates {
  std::vector<int> i, j;
  explicit Coordinates(int n) {
    for (int c = 0; c < n; ++c)
      for (int r = c; r < n; ++r) {
        i.push_back(r);
        j.push_back(c);
      }
  }
};

// ∂ (Aᵀ X + X A)_ij / ∂ x_ab for the variable x_ab = X_ab = X_ba (i >= j, a >= b):
// Σ_k A_ki X_kj meets it at (k, j) = (a, b) and (b, a); Σ_k X_ik A_kj at (i, k) = (a, b)
// and (b, a) — once each when a = b.
double entry(const Eigen::MatrixXd& A, long i, long j, long a, long b) {
  double v = 0.0;
  if (j == b) v += A(a, i);
  if (j == a && a != b) v += A(b, i);
  if (i == a) v += A(b, j);
  if (i == b && a != b) v += A(a, j);
  return v;
}

}  // namespace

const OptionsSchema<LyapunovOptions>& LyapunovOptions::settings() {
  static const OptionsSchema<LyapunovOptions> schema =
      OptionsSchema<LyapunovOptions>("lyapunov")
          .integer("n", &LyapunovOptions::n, "order of A and X (n(n+1)/2 unknowns)", Range::at_least(1))
          .integer("seed", &LyapunovOptions::seed, "seed of A and X*", Range::at_least(0));
  return schema;
}

LyapunovProblem::LyapunovProblem(const LyapunovOptions& options)
    : MatrixEquationProblem(triangle(checked(options).n), triangle(options.n)),
      options_(options),
      n_(static_cast<int>(options.n)) {
  const std::uint64_t seed = options_.seed;
  const Eigen::MatrixXd G = matrix_equations::gaussian(seed, kE, n_, n_);
  Eigen::MatrixXd E = G + G.transpose();
  if (E.norm() > 0) E *= 0.25 / E.norm();
  const Eigen::MatrixXd H = matrix_equations::gaussian(seed, kK, n_, n_);
  Eigen::MatrixXd K = H - H.transpose();
  if (K.norm() > 0) K *= 0.5 / K.norm();
  A0_ = -2.0 * Eigen::MatrixXd::Identity(n_, n_) - E + K;
  const Eigen::MatrixXd O = matrix_equations::orthogonal(seed, kOX, n_);
  Eigen::VectorXd d(n_);
  for (int i = 0; i < n_; ++i) d[i] = 1.0 + counter_uniform(seed, kDX, i);
  X0_ = O * d.asDiagonal() * O.transpose();
  rot_a_ = std::make_unique<SmoothRotation>(seed, kWA, n_);
  rot_x_ = std::make_unique<SmoothRotation>(seed, kWX, n_);
  const Coordinates at(n_);
  row_i_.assign(at.i.begin(), at.i.end());
  row_j_.assign(at.j.begin(), at.j.end());
}

struct LyapunovProblem::Scratch final : ProblemWorkspace {
  explicit Scratch(int n) : A(n, n), X(n, n), move_a(n, n), move_x(n, n) {}
  Eigen::MatrixXd A, X;
  matrix_equations::MoveScratch move_a, move_x;
};

std::unique_ptr<ProblemWorkspace> LyapunovProblem::make_scratch() const {
  return std::make_unique<Scratch>(n_);
}

LyapunovProblem::~LyapunovProblem() = default;

std::string LyapunovProblem::name() const { return "lyapunov (n = " + std::to_string(n_) + ")"; }

Eigen::MatrixXd LyapunovProblem::A(double t) const { return moved(*rot_a_, A0_, *rot_a_, t, false); }

Eigen::MatrixXd LyapunovProblem::Q(double t) const {
  const Eigen::MatrixXd a = A(t), X = moved(*rot_x_, X0_, *rot_x_, t, false);
  return -(a.transpose() * X + X * a);
}

Eigen::MatrixXd LyapunovProblem::unpack(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::MatrixXd X(n_, n_);
  for (long j = 0; j < n_; ++j)
    for (long i = j; i < n_; ++i) X(i, j) = X(j, i) = x[index_of(n_, i, j)];
  return X;
}

Eigen::VectorXd LyapunovProblem::pack(const Eigen::MatrixXd& X) const {
  Eigen::VectorXd x(triangle(n_));
  pack_into(X, x);
  return x;
}

void LyapunovProblem::pack_into(const Eigen::MatrixXd& X, Eigen::Ref<Eigen::VectorXd> x) const {
  for (long j = 0; j < n_; ++j)
    for (long i = j; i < n_; ++i) x[index_of(n_, i, j)] = X(i, j);
}

// Column (a, b) meets the rows (i, j) that share an index with it: j or i in {a, b}.
Eigen::SparseMatrix<double> LyapunovProblem::jacobian_pattern() const {
  const Coordinates at(n_);
  const int N = triangle(n_);
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<long> rows;
  for (int col = 0; col < N; ++col) {
    const long a = at.i[col], b = at.j[col];
    rows.clear();
    for (const long s : {a, b})
      for (long k = 0; k < n_; ++k)  // (k, s) or (s, k), whichever is lower
        rows.push_back(k >= s ? index_of(n_, k, s) : index_of(n_, s, k));
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    for (const long row : rows) entries.emplace_back(static_cast<int>(row), col, 0.0);
  }
  Eigen::SparseMatrix<double> P(N, N);
  P.setFromTriplets(entries.begin(), entries.end());
  P.makeCompressed();
  return P;
}

void LyapunovProblem::fill(const Eigen::MatrixXd& A, Eigen::SparseMatrix<double>& out) const {
  for (int col = 0; col < out.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(out, col); it; ++it)
      it.valueRef() = entry(A, row_i_[it.row()], row_j_[it.row()], row_i_[col], row_j_[col]);
}

void LyapunovProblem::P_values(double t, ProblemWorkspace* scratch,
                               Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  matrix_equations::moved_into(*rot_a_, A0_, *rot_a_, t, false, s.move_a, s.A);
  fill(s.A, out);
}

void LyapunovProblem::P_dot_values(double t, ProblemWorkspace* scratch,
                                   Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  matrix_equations::moved_into(*rot_a_, A0_, *rot_a_, t, true, s.move_a, s.A);
  fill(s.A, out);
}

// −vech(Q) = vech(Aᵀ X* + X* A) = P x*, and its derivative Ṗ x* + P ẋ*.
void LyapunovProblem::q(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const {
  auto& s = static_cast<Scratch&>(*terms.own);
  matrix_equations::moved_into(*rot_x_, X0_, *rot_x_, t, false, s.move_x, s.X);
  pack_into(s.X, terms.scratch);
  terms.rows.multiply(terms.P, terms.scratch, out);
}

void LyapunovProblem::q_dot(double t, const SparseLinearTerms& terms, Eigen::Ref<Eigen::VectorXd> out) const {
  auto& s = static_cast<Scratch&>(*terms.own);
  matrix_equations::moved_into(*rot_x_, X0_, *rot_x_, t, false, s.move_x, s.X);
  pack_into(s.X, terms.scratch);
  terms.rows.multiply(*terms.P_dot, terms.scratch, out);
  matrix_equations::moved_into(*rot_x_, X0_, *rot_x_, t, true, s.move_x, s.X);
  pack_into(s.X, terms.scratch);
  terms.rows.multiply_add(terms.P, terms.scratch, out);
}

Eigen::VectorXd LyapunovProblem::exact_solution(double t) const {
  return pack(moved(*rot_x_, X0_, *rot_x_, t, false));
}

Eigen::VectorXd LyapunovProblem::exact_solution_rate(double t) const {
  return pack(moved(*rot_x_, X0_, *rot_x_, t, true));
}

}  // namespace tvsolve
