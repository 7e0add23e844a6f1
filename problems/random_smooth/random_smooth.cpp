#include "tvsolve/problems/random_smooth.hpp"

#include "tvsolve/disturbance.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve {
namespace {

// Each draw has its own stream: (seed, stream, index).
enum Stream : std::uint64_t { kU, kV, kS, kP1, kP2, kQ0, kQ1, kQ2, kW };

Eigen::MatrixXd gaussian(std::uint64_t seed, Stream stream, int rows, int cols) {
  Eigen::MatrixXd g(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      g(i, j) = counter_normal(seed, stream, static_cast<std::uint64_t>(j) * rows + i);
  return g;
}

Eigen::MatrixXd orthonormal_columns(std::uint64_t seed, Stream stream, int rows, int cols) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(seed, stream, rows, rows));
  return qr.householderQ() * Eigen::MatrixXd::Identity(rows, cols);
}

// g scaled to spectral norm `norm`.
Eigen::MatrixXd with_norm(const Eigen::MatrixXd& g, double norm) {
  return g * (norm / Eigen::JacobiSVD<Eigen::MatrixXd>(g).singularValues()(0));
}

}  // namespace

RandomSmoothSystem::RandomSmoothSystem(int m, int n, std::uint64_t seed)
    : LinearProblem(m, n), seed_(seed) {
  if (m < 1 || n < m || n > 1000)
    throw std::invalid_argument("random-smooth: need 1 <= m <= n <= 1000 for full row rank, got m = " +
                                std::to_string(m) + ", n = " + std::to_string(n));
  Eigen::VectorXd s(m);
  for (int i = 0; i < m; ++i) s[i] = 1.0 + counter_uniform(seed, kS, i);
  P0_ = orthonormal_columns(seed, kU, m, m) * s.asDiagonal() *
        orthonormal_columns(seed, kV, n, m).transpose();
  P1_ = with_norm(gaussian(seed, kP1, m, n), 0.25);
  P2_ = with_norm(gaussian(seed, kP2, m, n), 0.25);
  q0_ = gaussian(seed, kQ0, m, 1);
  q1_ = gaussian(seed, kQ1, m, 1);
  q2_ = gaussian(seed, kQ2, m, 1);
  for (int i = 0; i < 4; ++i) w_[i] = 0.5 + counter_uniform(seed, kW, i);
  floor_ = s.minCoeff() - 0.5;
}

void RandomSmoothSystem::P(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out = P0_ + std::sin(w_[0] * t) * P1_ + std::cos(w_[1] * t) * P2_;
}

void RandomSmoothSystem::P_dot(double t, Eigen::Ref<Eigen::MatrixXd> out) const {
  out = (w_[0] * std::cos(w_[0] * t)) * P1_ - (w_[1] * std::sin(w_[1] * t)) * P2_;
}

void RandomSmoothSystem::q(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  out = q0_ + std::sin(w_[2] * t) * q1_ + std::cos(w_[3] * t) * q2_;
}

void RandomSmoothSystem::q_dot(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  out = (w_[2] * std::cos(w_[2] * t)) * q1_ - (w_[3] * std::sin(w_[3] * t)) * q2_;
}

}  // namespace tvsolve
