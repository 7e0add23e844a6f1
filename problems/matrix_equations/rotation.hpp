// What the matrix-equation problems share: seeded dense draws, and the smooth
// orthogonal family Q(t) = W R(t) Wᵀ that moves their coefficients in time
// without changing their singular values or eigenvalues (R(t) turns the
// coordinate pairs (2k, 2k+1) by the angle ω_k t, ω_k in [1/2, 3/2]; with n odd
// the last coordinate stays). Exact conditioning at every t, exact inverses,
// and closed-form derivatives follow from Q's orthogonality.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <string>

namespace tvsolve::matrix_equations {

// Each draw of a problem has its own stream of the counter-based generator
// (disturbance.hpp): (seed, stream, index), the same bits on every platform.
Eigen::MatrixXd gaussian(std::uint64_t seed, std::uint64_t stream, int rows, int cols);
// An n x n orthogonal matrix: the Q of a Gaussian's QR.
Eigen::MatrixXd orthogonal(std::uint64_t seed, std::uint64_t stream, int n);
// A Gaussian scaled to Frobenius norm `norm`, so its spectral norm is at most `norm`.
Eigen::MatrixXd bounded(std::uint64_t seed, std::uint64_t stream, int rows, int cols, double norm);

class SmoothRotation {
 public:
  SmoothRotation() = default;
  // Draws W from `stream` and the speeds from `stream + 1`.
  SmoothRotation(std::uint64_t seed, std::uint64_t stream, int n);

  int size() const { return static_cast<int>(W_.rows()); }
  const Eigen::MatrixXd& W() const { return W_; }
  // M ← R(t) M, or Ṙ(t) M when `derivative` (M has size() rows).
  void turn_rows(double t, Eigen::Ref<Eigen::MatrixXd> M, bool derivative) const;

 private:
  Eigen::MatrixXd W_;
  Eigen::VectorXd speeds_;
};

// W_L R_L(t) C R_R(t)ᵀ W_Rᵀ = Q_L(t) (W_L C W_Rᵀ) Q_R(t)ᵀ, or its time derivative when
// `derivative`: C moved by two rotations (the same one for a similarity).
Eigen::MatrixXd moved(const SmoothRotation& left, const Eigen::MatrixXd& C,
                      const SmoothRotation& right, double t, bool derivative);

// The matrices moved_into works in, sized once for a C of rows x cols: a problem keeps one per
// moved coefficient in its per-run scratch, so that a sample allocates nothing.
struct MoveScratch {
  MoveScratch() = default;
  MoveScratch(int rows, int cols);
  Eigen::MatrixXd turned, turned_t, inner, half;  // rows x cols, cols x rows, rows x cols, rows x cols
};

// out = moved(left, C, right, t, derivative), bit for bit, in `scratch` (out: C's size).
void moved_into(const SmoothRotation& left, const Eigen::MatrixXd& C, const SmoothRotation& right,
                double t, bool derivative, MoveScratch& scratch, Eigen::Ref<Eigen::MatrixXd> out);

// Throws std::invalid_argument "PROBLEM: KEY = V must be in [lo, hi]" unless lo <= v <= hi.
void check_dimension(const std::string& problem, const std::string& key, long v, long lo, long hi);

}  // namespace tvsolve::matrix_equations
