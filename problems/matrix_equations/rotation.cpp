#include "rotation.hpp"

#include "tvsolve/disturbance.hpp"

#include <cmath>
#include <stdexcept>

namespace tvsolve::matrix_equations {

Eigen::MatrixXd gaussian(std::uint64_t seed, std::uint64_t stream, int rows, int cols) {
  Eigen::MatrixXd g(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      g(i, j) = counter_normal(seed, stream, static_cast<std::uint64_t>(j) * rows + i);
  return g;
}

Eigen::MatrixXd orthogonal(std::uint64_t seed, std::uint64_t stream, int n) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(seed, stream, n, n));
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

Eigen::MatrixXd bounded(std::uint64_t seed, std::uint64_t stream, int rows, int cols, double norm) {
  const Eigen::MatrixXd g = gaussian(seed, stream, rows, cols);
  return g * (norm / g.norm());
}

SmoothRotation::SmoothRotation(std::uint64_t seed, std::uint64_t stream, int n)
    : W_(orthogonal(seed, stream, n)), speeds_(n / 2) {
  for (int k = 0; k < n / 2; ++k) speeds_[k] = 0.5 + counter_uniform(seed, stream + 1, k);
}

void SmoothRotation::turn_rows(double t, Eigen::Ref<Eigen::MatrixXd> M, bool derivative) const {
  for (Eigen::Index k = 0; k < speeds_.size(); ++k) {
    const double w = speeds_[k], c = std::cos(w * t), s = std::sin(w * t);
    // R's block [c, −s; s, c]; its derivative w [−s, −c; c, −s].
    const double r00 = derivative ? -w * s : c, r01 = derivative ? -w * c : -s;
    const double r10 = derivative ? w * c : s, r11 = derivative ? -w * s : c;
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      const double a = M(2 * k, j), b = M(2 * k + 1, j);
      M(2 * k, j) = r00 * a + r01 * b;
      M(2 * k + 1, j) = r10 * a + r11 * b;
    }
  }
  if (derivative && size() % 2 == 1) M.row(size() - 1).setZero();
}

MoveScratch::MoveScratch(int rows, int cols)
    : turned(rows, cols), turned_t(cols, rows), inner(rows, cols), half(rows, cols) {}

namespace {

// (R_L C R_Rᵀ)ᵀ = R_R (R_L C)ᵀ, each factor or its derivative, into s.half.
void turned_both(const SmoothRotation& left, const Eigen::MatrixXd& C, const SmoothRotation& right,
                 double t, bool d_left, bool d_right, MoveScratch& s) {
  s.turned = C;
  left.turn_rows(t, s.turned, d_left);
  s.turned_t = s.turned.transpose();
  right.turn_rows(t, s.turned_t, d_right);
  s.half = s.turned_t.transpose();
}

}  // namespace

void moved_into(const SmoothRotation& left, const Eigen::MatrixXd& C, const SmoothRotation& right,
                double t, bool derivative, MoveScratch& s, Eigen::Ref<Eigen::MatrixXd> out) {
  // The derivative by the product rule.
  turned_both(left, C, right, t, derivative, false, s);
  s.inner = s.half;
  if (derivative) {
    turned_both(left, C, right, t, false, true, s);
    s.inner += s.half;
  }
  s.half.noalias() = left.W() * s.inner;
  out.noalias() = s.half * right.W().transpose();
}

Eigen::MatrixXd moved(const SmoothRotation& left, const Eigen::MatrixXd& C,
                      const SmoothRotation& right, double t, bool derivative) {
  MoveScratch scratch(static_cast<int>(C.rows()), static_cast<int>(C.cols()));
  Eigen::MatrixXd out(C.rows(), C.cols());
  moved_into(left, C, right, t, derivative, scratch, out);
  return out;
}

void check_dimension(const std::string& problem, const std::string& key, long v, long lo, long hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(problem + ": " + key + " = " + std::to_string(v) + " must be in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace tvsolve::matrix_equations
