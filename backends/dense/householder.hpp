// Householder reflectors of Eigen's QR decompositions, applied to one vector
// on the caller's buffers. Eigen's own householderQ() products and solve()
// allocate temporaries per call (and per reflector, blocked, from 48 on);
// these loops do the same arithmetic without them, at any size.
#pragma once

#include <Eigen/Dense>

namespace tvsolve::detail {

// [head; tail] ← (I − τ v vᵀ) [head; tail] with v = [1; essential].
template <class Tail, class Essential>
void reflect(double& head, Tail tail, const Essential& essential, double tau) {
  const double w = head + essential.dot(tail);
  head -= tau * w;
  tail -= (tau * w) * essential;
}

// v ← Qᵀ v for Q = H₀ ⋯ H_{count−1}, reflector k stored below the diagonal of
// column k of `qr` (Eigen's matrixQR()) with coefficient tau(k).
template <class Vector>
void apply_q_transpose(const Eigen::MatrixXd& qr, const Eigen::VectorXd& tau, Eigen::Index count,
                       Vector&& v) {
  const Eigen::Index rows = qr.rows();
  for (Eigen::Index k = 0; k < count; ++k)
    reflect(v(k), v.tail(rows - k - 1), qr.col(k).tail(rows - k - 1), tau(k));
}

// v ← Q v, the same Q.
template <class Vector>
void apply_q(const Eigen::MatrixXd& qr, const Eigen::VectorXd& tau, Eigen::Index count,
             Vector&& v) {
  const Eigen::Index rows = qr.rows();
  for (Eigen::Index k = count - 1; k >= 0; --k)
    reflect(v(k), v.tail(rows - k - 1), qr.col(k).tail(rows - k - 1), tau(k));
}

}  // namespace tvsolve::detail
