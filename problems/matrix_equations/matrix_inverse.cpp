// matrix-inverse: A(t) X = I, x = vec(X), P = I ⊗ A (include/tvsolve/problems/matrix_equations.hpp).
#include "tvsolve/problems/matrix_equations.hpp"

#include "../sparse/sizing.hpp"
#include "rotation.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tvsolve {

using matrix_equations::MoveScratch;
using matrix_equations::SmoothRotation;

struct MatrixInverseProblem::Scratch final : ProblemWorkspace {
  explicit Scratch(int n) : A(n, n), move(n, n) {}
  Eigen::MatrixXd A;
  MoveScratch move;
};

namespace {

enum Stream : std::uint64_t { kU = 1, kV = 2, kWL = 3, kWR = 5 };  // kW + 1: the speeds

// The problem's order: 2 for zhang, n for random (checked).
int order_of(const MatrixInverseOptions& o) {
  std::string why;
  if (!MatrixInverseOptions::settings().valid(o, &why)) throw std::invalid_argument(why);
  if (o.family == InverseFamily::Zhang) return 2;
  const double n = static_cast<double>(o.n);
  sparse_problems::check_size("matrix-inverse", "n = " + std::to_string(o.n), n * n, n * n, n * n * n);
  return static_cast<int>(o.n);
}

}  // namespace

const OptionsSchema<MatrixInverseOptions>& MatrixInverseOptions::settings() {
  static const OptionsSchema<MatrixInverseOptions> schema =
      OptionsSchema<MatrixInverseOptions>("matrix-inverse")
          .choice("family", &MatrixInverseOptions::family,
                  {{"zhang", InverseFamily::Zhang}, {"random", InverseFamily::Random}},
                  "zhang: the classic 2x2 [sin t, cos t; -cos t, sin t]; random: n x n with "
                  "cond(A(t)) = cond")
          .integer("n", &MatrixInverseOptions::n, "random: the order of A (n^2 unknowns)",
                   Range::at_least(1))
          .integer("seed", &MatrixInverseOptions::seed, "random: seed of A", Range::at_least(0))
          .real("cond", &MatrixInverseOptions::cond,
                "random: the condition number of A(t), the same at every t", Range::closed(1, 1e12));
  return schema;
}

MatrixInverseProblem::MatrixInverseProblem(const MatrixInverseOptions& options)
    : MatrixEquationProblem(order_of(options) * order_of(options), order_of(options) * order_of(options)),
      options_(options),
      n_(order_of(options)) {
  if (options_.family == InverseFamily::Zhang) return;
  const std::uint64_t seed = options_.seed;
  Eigen::VectorXd s(n_);
  for (int i = 0; i < n_; ++i) s[i] = n_ == 1 ? 1.0 : std::pow(options_.cond, static_cast<double>(i) / (n_ - 1));
  const Eigen::MatrixXd U = matrix_equations::orthogonal(seed, kU, n_);
  const Eigen::MatrixXd V = matrix_equations::orthogonal(seed, kV, n_);
  left_ = std::make_unique<SmoothRotation>(seed, kWL, n_);
  right_ = std::make_unique<SmoothRotation>(seed, kWR, n_);
  B_ = left_->W().transpose() * U * s.asDiagonal() * V.transpose() * right_->W();
  Binv_ = right_->W().transpose() * V * s.cwiseInverse().asDiagonal() * U.transpose() * left_->W();
}

MatrixInverseProblem::~MatrixInverseProblem() = default;

std::string MatrixInverseProblem::name() const {
  if (options_.family == InverseFamily::Zhang) return "matrix-inverse (zhang, 2 x 2)";
  TextStream text;
  text << "matrix-inverse (random, n = " << n_ << ", cond " << options_.cond << ")";
  return text.str();
}

void MatrixInverseProblem::A_into(double t, bool derivative, Scratch& s) const {
  if (left_) return matrix_equations::moved_into(*left_, B_, *right_, t, derivative, s.move, s.A);
  if (derivative)
    s.A << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  else
    s.A << std::sin(t), std::cos(t), -std::cos(t), std::sin(t);
}

Eigen::MatrixXd MatrixInverseProblem::A(double t) const {
  Scratch s(n_);
  A_into(t, false, s);
  return s.A;
}

Eigen::MatrixXd MatrixInverseProblem::A_dot(double t) const {
  Scratch s(n_);
  A_into(t, true, s);
  return s.A;
}

std::unique_ptr<ProblemWorkspace> MatrixInverseProblem::make_scratch() const {
  return std::make_unique<Scratch>(n_);
}

// Column b·n + c of I ⊗ A holds A(:, c) in rows b·n …: the values are n copies of vec(A).
Eigen::SparseMatrix<double> MatrixInverseProblem::jacobian_pattern() const {
  const long n = n_, N = n * n;
  Eigen::SparseMatrix<double> P(static_cast<int>(N), static_cast<int>(N));
  P.resizeNonZeros(static_cast<Eigen::Index>(N * n));
  int* outer = P.outerIndexPtr();
  int* inner = P.innerIndexPtr();
  for (long j = 0; j < N; ++j) {
    outer[j] = static_cast<int>(j * n);
    for (long r = 0; r < n; ++r) inner[j * n + r] = static_cast<int>((j / n) * n + r);
  }
  outer[N] = static_cast<int>(N * n);
  std::fill(P.valuePtr(), P.valuePtr() + N * n, 0.0);
  return P;
}

namespace {

void copies(const Eigen::MatrixXd& A, Eigen::SparseMatrix<double>& out) {
  const long block = A.size();
  for (long b = 0; b < A.cols(); ++b)
    std::memcpy(out.valuePtr() + b * block, A.data(), sizeof(double) * static_cast<size_t>(block));
}

}  // namespace

void MatrixInverseProblem::P_values(double t, ProblemWorkspace* scratch,
                                    Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  A_into(t, false, s);
  copies(s.A, out);
}

void MatrixInverseProblem::P_dot_values(double t, ProblemWorkspace* scratch,
                                        Eigen::SparseMatrix<double>& out) const {
  auto& s = static_cast<Scratch&>(*scratch);
  A_into(t, true, s);
  copies(s.A, out);
}

void MatrixInverseProblem::q(double, const SparseLinearTerms&, Eigen::Ref<Eigen::VectorXd> out) const {
  out.setZero();
  for (int i = 0; i < n_; ++i) out[static_cast<Eigen::Index>(i) * n_ + i] = 1.0;  // vec(I)
}

void MatrixInverseProblem::q_dot(double, const SparseLinearTerms&, Eigen::Ref<Eigen::VectorXd> out) const {
  out.setZero();
}

Eigen::VectorXd MatrixInverseProblem::exact_solution(double t) const {
  if (!left_) return A(t).transpose().reshaped();
  return matrix_equations::moved(*right_, Binv_, *left_, t, false).reshaped();
}

Eigen::VectorXd MatrixInverseProblem::exact_solution_rate(double t) const {
  if (!left_) return A_dot(t).transpose().reshaped();
  return matrix_equations::moved(*right_, Binv_, *left_, t, true).reshaped();
}

}  // namespace tvsolve
