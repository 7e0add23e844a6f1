// qp: the KKT system of an equality-constrained QP (include/tvsolve/problems/qp.hpp).
#include "tvsolve/problems/qp.hpp"

#include "tvsolve/disturbance.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

// Streams of their own, apart from random-smooth's (which draws A and b from the same seed).
enum Stream : std::uint64_t { kU = 101, kS, kQ1, kQ2, kC0, kC1, kW };

Eigen::MatrixXd gaussian(std::uint64_t seed, Stream stream, int rows, int cols) {
  Eigen::MatrixXd g(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      g(i, j) = counter_normal(seed, stream, static_cast<std::uint64_t>(j) * rows + i);
  return g;
}

// A symmetric matrix of spectral norm 1/4.
Eigen::MatrixXd symmetric_quarter(std::uint64_t seed, Stream stream, int n) {
  const Eigen::MatrixXd g = gaussian(seed, stream, n, n);
  const Eigen::MatrixXd s = g + g.transpose();
  const double norm = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s, Eigen::EigenvaluesOnly)
                          .eigenvalues()
                          .cwiseAbs()
                          .maxCoeff();
  return norm > 0 ? Eigen::MatrixXd(s * (0.25 / norm)) : Eigen::MatrixXd::Zero(n, n);
}

int checked_n(int n, int m) {
  if (m < 1 || n < m || n > 1000)
    throw std::invalid_argument("qp: need 1 <= m <= n <= 1000 (m constraints of full row rank on "
                                "n variables), got n = " + std::to_string(n) + ", m = " +
                                std::to_string(m));
  return n;
}

}  // namespace

QuadraticProgram::QuadraticProgram(int n, int m, std::uint64_t seed)
    : LinearProblem(checked_n(n, m) + m, n + m), n_(n), m_(m), constraints_(m, n, seed) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(seed, kU, n, n));
  const Eigen::MatrixXd U = qr.householderQ();
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = 1.0 + counter_uniform(seed, kS, i);
  const Eigen::MatrixXd Q0 = U * s.asDiagonal() * U.transpose();
  Q0_ = 0.5 * (Q0 + Q0.transpose());  // symmetric to the last bit (no aliasing: Q0 is apart)
  Q1_ = symmetric_quarter(seed, kQ1, n);
  Q2_ = symmetric_quarter(seed, kQ2, n);
  c0_ = gaussian(seed, kC0, n, 1);
  c1_ = gaussian(seed, kC1, n, 1);
  for (int i = 0; i < 3; ++i) w_[i] = 0.5 + counter_uniform(seed, kW, i);
}

std::string QuadraticProgram::name() const {
  return "qp (" + std::to_string(n_) + " variables, " + std::to_string(m_) + " constraints)";
}

void QuadraticProgram::Q(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out = Q0_ + std::sin(w_[0] * t) * Q1_ + std::cos(w_[1] * t) * Q2_;
}

// A (and Ȧ) are written straight into K's lower-left block and mirrored: no matrix is made per
// sample (a batch shares the problem between threads, so it holds no scratch either).
void QuadraticProgram::P(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  Q(t, out.topLeftCorner(n_, n_));
  constraints_.P(t, out.bottomLeftCorner(m_, n_));
  out.topRightCorner(n_, m_) = out.bottomLeftCorner(m_, n_).transpose();
}

void QuadraticProgram::P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out.setZero();
  out.topLeftCorner(n_, n_) =
      (w_[0] * std::cos(w_[0] * t)) * Q1_ - (w_[1] * std::sin(w_[1] * t)) * Q2_;
  constraints_.P_dot(t, out.bottomLeftCorner(m_, n_));
  out.topRightCorner(n_, m_) = out.bottomLeftCorner(m_, n_).transpose();
}

void QuadraticProgram::q(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  out.head(n_) = -(c0_ + std::sin(w_[2] * t) * c1_);
  constraints_.q(t, out.tail(m_));
}

void QuadraticProgram::q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  out.head(n_) = -(w_[2] * std::cos(w_[2] * t)) * c1_;
  constraints_.q_dot(t, out.tail(m_));
}

Eigen::VectorXd QuadraticProgram::exact_solution(double t) const {
  Eigen::MatrixXd K(rows(), cols());
  Eigen::VectorXd r(rows());
  P(t, K);
  q(t, r);
  return K.partialPivLu().solve(r);
}

Eigen::VectorXd QuadraticProgram::exact_derivative(double t) const {
  Eigen::MatrixXd K(rows(), cols()), K_dot(rows(), cols());
  Eigen::VectorXd r_dot(rows());
  P(t, K);
  P_dot(t, K_dot);
  q_dot(t, r_dot);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
  return lu.solve(r_dot - K_dot * exact_solution(t));
}

void register_qp(ProblemRegistry& registry) {
  registry.add("qp",
               "KKT system of min 1/2 x^T Q(t) x + c(t)^T x s.t. A(t) x = b(t): unknowns x and "
               "the multipliers; Q >= 1/2 I, sigma_min(A) >= 1/2",
               Schema()
                   .integer("n", 6, "variables x", Range::closed(1, 1000))
                   .integer("m", 3, "equality constraints, m <= n", Range::closed(1, 1000))
                   .integer("seed", 1, "seed of Q, c, A and b", Range::at_least(0))
                   .rule("m <= n",
                         [](const Settings& s) {
                           return s.integer("m") <= s.integer("n")
                                      ? std::string()
                                      : "m = " + std::to_string(s.integer("m")) +
                                            " constraints exceed the n = " +
                                            std::to_string(s.integer("n")) +
                                            " variables (A must have full row rank)";
                         }),
               [](const Settings& s, const BackendMaker&) -> std::unique_ptr<Problem> {
                 return std::make_unique<QuadraticProgram>(static_cast<int>(s.integer("n")),
                                                           static_cast<int>(s.integer("m")),
                                                           static_cast<std::uint64_t>(s.integer("seed")));
               });
}

}  // namespace tvsolve
