// matrix-sqrt: X² = A(t) (include/tvsolve/problems/matrix_sqrt.hpp).
#include "tvsolve/problems/matrix_sqrt.hpp"

#include "tvsolve/disturbance.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

enum Stream : std::uint64_t { kU = 201, kS, kA1, kA2, kW };

Eigen::MatrixXd gaussian(std::uint64_t seed, Stream stream, int n) {
  Eigen::MatrixXd g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      g(i, j) = counter_normal(seed, stream, static_cast<std::uint64_t>(j) * n + i);
  return g;
}

Eigen::MatrixXd symmetric_quarter(std::uint64_t seed, Stream stream, int n) {
  const Eigen::MatrixXd g = gaussian(seed, stream, n);
  const Eigen::MatrixXd s = g + g.transpose();
  const double norm = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s, Eigen::EigenvaluesOnly)
                          .eigenvalues()
                          .cwiseAbs()
                          .maxCoeff();
  return norm > 0 ? Eigen::MatrixXd(s * (0.25 / norm)) : Eigen::MatrixXd::Zero(n, n);
}

int checked(int n) {
  if (n < 1 || n > 100)
    throw std::invalid_argument("matrix-sqrt: n = " + std::to_string(n) +
                                " must be in [1, 100] (n^2 unknowns, n^2 (2n - 1) entries of J)");
  return n;
}

}  // namespace

MatrixSquareRoot::MatrixSquareRoot(int n, std::uint64_t seed) : n_(checked(n)) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(seed, kU, n));
  const Eigen::MatrixXd U = qr.householderQ();
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = 1.0 + counter_uniform(seed, kS, i);
  const Eigen::MatrixXd A0 = U * s.asDiagonal() * U.transpose();
  A0_ = 0.5 * (A0 + A0.transpose());  // symmetric to the last bit (no aliasing: A0 is apart)
  A1_ = symmetric_quarter(seed, kA1, n);
  A2_ = symmetric_quarter(seed, kA2, n);
  for (int i = 0; i < 2; ++i) w_[i] = 0.5 + counter_uniform(seed, kW, i);
}

std::string MatrixSquareRoot::name() const {
  return "matrix-sqrt (" + std::to_string(n_) + " x " + std::to_string(n_) + ")";
}

void MatrixSquareRoot::A(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out = A0_ + std::sin(w_[0] * t) * A1_ + std::cos(w_[1] * t) * A2_;
}

void MatrixSquareRoot::A_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out = (w_[0] * std::cos(w_[0] * t)) * A1_ - (w_[1] * std::sin(w_[1] * t)) * A2_;
}

// Column j = p + q n, in row order: (p, j') for j' < q, then the block of rows (·, q), then
// (p, j') for j' > q.
Eigen::SparseMatrix<double> MatrixSquareRoot::jacobian_pattern() const {
  const int n = n_, N = n * n;
  Eigen::SparseMatrix<double> J(N, N);
  J.reserve(Eigen::VectorXi::Constant(N, 2 * n - 1));
  for (int q = 0; q < n; ++q)
    for (int p = 0; p < n; ++p) {
      const int j = p + q * n;
      for (int c = 0; c < q; ++c) J.insert(p + c * n, j) = 0.0;
      for (int i = 0; i < n; ++i) J.insert(i + q * n, j) = 0.0;
      for (int c = q + 1; c < n; ++c) J.insert(p + c * n, j) = 0.0;
    }
  J.makeCompressed();
  return J;
}

void MatrixSquareRoot::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                const EvalRequest& request, Evaluation& out) const {
  const int n = n_;
  const Eigen::Map<const Eigen::MatrixXd> X(x.data(), n, n);
  Eigen::Map<Eigen::MatrixXd> F(out.f.data(), n, n);
  A(t, F);
  F = -F;
  F.noalias() += X * X;  // X² − A without a temporary for the product
  if (request.time_derivative) {
    Eigen::Map<Eigen::MatrixXd> F_t(out.f_t.data(), n, n);
    A_dot(t, F_t);
    F_t = -F_t;
  }
  if (!request.jacobian) return;
  // d(X²)[E_pq] = X E_pq + E_pq X: row (i, q) gets X_ip, row (p, c) gets X_qc.
  double* values = out.J_f_x_sparse.valuePtr();
  int k = 0;
  for (int q = 0; q < n; ++q)
    for (int p = 0; p < n; ++p) {
      for (int c = 0; c < q; ++c) values[k++] = X(q, c);
      for (int i = 0; i < n; ++i) values[k++] = X(i, p) + (i == p ? X(q, q) : 0.0);
      for (int c = q + 1; c < n; ++c) values[k++] = X(q, c);
    }
}

Eigen::VectorXd MatrixSquareRoot::default_initial_state() const {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n_, n_);
  return Eigen::Map<const Eigen::VectorXd>(I.data(), n_ * n_);
}

Eigen::VectorXd MatrixSquareRoot::exact_solution(double t) const {
  Eigen::MatrixXd At(n_, n_);
  A(t, At);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(At);
  const Eigen::MatrixXd X = eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() *
                            eig.eigenvectors().transpose();
  return Eigen::Map<const Eigen::VectorXd>(X.data(), n_ * n_);
}

Eigen::VectorXd MatrixSquareRoot::exact_derivative(double t) const {
  Eigen::MatrixXd At(n_, n_), Ad(n_, n_);
  A(t, At);
  A_dot(t, Ad);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(At);
  const Eigen::MatrixXd& V = eig.eigenvectors();
  const Eigen::VectorXd r = eig.eigenvalues().cwiseSqrt();
  Eigen::MatrixXd M = V.transpose() * Ad * V;  // X Ẋ + Ẋ X = Ȧ in the eigenbasis of X
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) M(i, j) /= r[i] + r[j];
  const Eigen::MatrixXd X_dot = V * M * V.transpose();
  return Eigen::Map<const Eigen::VectorXd>(X_dot.data(), n_ * n_);
}

void register_matrix_sqrt(ProblemRegistry& registry) {
  registry.add("matrix-sqrt",
               "X^2 = A(t), A symmetric positive definite (eigenvalues in [1/2, 5/2]), x = vec(X); "
               "sparse J = I (x) X + X^T (x) I; the principal root as reference",
               Schema()
                   .integer("n", 4, "side of X and A (n^2 unknowns)", Range::closed(1, 100))
                   .integer("seed", 1, "seed of A(t)", Range::at_least(0)),
               [](const Settings& s, const BackendMaker&) -> std::unique_ptr<Problem> {
                 return std::make_unique<MatrixSquareRoot>(
                     static_cast<int>(s.integer("n")), static_cast<std::uint64_t>(s.integer("seed")));
               });
}

}  // namespace tvsolve
