#include "normal_equations.hpp"

#include <algorithm>
#include <cmath>

namespace tvsolve::detail {
namespace {

// Eigen's matrix products and triangular solves take their packing buffers
// from the stack up to EIGEN_STACK_ALLOCATION_LIMIT bytes and from the heap
// above it. Pieces of at most kTile × kDepth keep every buffer on the stack
// (at most kTile · kDepth doubles, 64 KB), whatever the size of J.
constexpr Eigen::Index kTile = 64;
constexpr Eigen::Index kDepth = 128;
static_assert(kTile * kDepth * sizeof(double) <= EIGEN_STACK_ALLOCATION_LIMIT,
              "the tiles must fit Eigen's stack buffers");

// The lower triangle of G = X Xᵀ (X = J when wide, Jᵀ when tall).
template <class X>
void form_lower_gram(const X& x, Eigen::MatrixXd& gram) {
  const Eigen::Index size = x.rows(), depth = x.cols();
  gram.resize(size, size);
  if (static_cast<std::size_t>(size * depth) * sizeof(double) <= EIGEN_STACK_ALLOCATION_LIMIT) {
    // Small: one product, whose buffers (at most size · depth doubles) fit.
    // A full product, not a symmetric rank update: Eigen's rankUpdate
    // measured 2–4× slower at 10 × 11 and 200 × 220.
    gram.noalias() = x * x.transpose();
    return;
  }
  gram.setZero();  // the strict upper triangle stays zero
  for (Eigen::Index j0 = 0; j0 < size; j0 += kTile) {
    const Eigen::Index jb = std::min(kTile, size - j0);
    for (Eigen::Index i0 = j0; i0 < size; i0 += kTile) {
      const Eigen::Index ib = std::min(kTile, size - i0);
      auto tile = gram.block(i0, j0, ib, jb);
      for (Eigen::Index k0 = 0; k0 < depth; k0 += kDepth) {
        const Eigen::Index kb = std::min(kDepth, depth - k0);
        tile.noalias() += x.block(i0, k0, ib, kb) * x.block(j0, k0, jb, kb).transpose();
      }
    }
  }
}

// L of a (lower triangle, in place); false when a is not positive definite.
// Up to 2·kTile, Eigen's blocked LLT, whose panels are then at most 16 wide;
// above, the same right-looking algorithm on tiles.
bool cholesky_in_place(Eigen::MatrixXd& a) {
  const Eigen::Index size = a.rows();
  if (size <= 2 * kTile) {
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a);
    return llt.info() == Eigen::Success;
  }
  for (Eigen::Index k0 = 0; k0 < size; k0 += kTile) {
    const Eigen::Index kb = std::min(kTile, size - k0);
    auto diagonal = a.block(k0, k0, kb, kb);
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(diagonal);
    if (llt.info() != Eigen::Success) return false;
    // The panel below: A21 ← A21 L11⁻ᵀ.
    for (Eigen::Index i0 = k0 + kb; i0 < size; i0 += kTile) {
      const Eigen::Index ib = std::min(kTile, size - i0);
      diagonal.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(
          a.block(i0, k0, ib, kb));
    }
    // The trailing lower triangle: A22 ← A22 − L21 L21ᵀ.
    for (Eigen::Index j0 = k0 + kb; j0 < size; j0 += kTile) {
      const Eigen::Index jb = std::min(kTile, size - j0);
      for (Eigen::Index i0 = j0; i0 < size; i0 += kTile) {
        const Eigen::Index ib = std::min(kTile, size - i0);
        a.block(i0, j0, ib, jb).noalias() -=
            a.block(i0, k0, ib, kb) * a.block(j0, k0, jb, kb).transpose();
      }
    }
  }
  return true;
}

}  // namespace

void NormalEquations::form(const Eigen::MatrixXd& J) {
  wide_ = J.rows() <= J.cols();
  jacobian_ = J;
  if (wide_)
    form_lower_gram(J, gram_);
  else
    form_lower_gram(J.transpose(), gram_);
}

bool NormalEquations::factor(double shift) {
  factor_ = gram_;
  factor_.diagonal().array() += shift;
  return cholesky_in_place(factor_);
}

double NormalEquations::gram_norm1() const {
  // Column j of G: its lower part, and row j left of the diagonal (= column j above it).
  const Eigen::Index size = gram_.rows();
  double largest = 0.0;
  for (Eigen::Index j = 0; j < size; ++j) {
    const double sum = gram_.col(j).tail(size - j).cwiseAbs().sum() +
                       gram_.row(j).head(j).cwiseAbs().sum();
    largest = std::max(largest, sum);
  }
  return largest;
}

double NormalEquations::condition_bound() {
  const Eigen::Index size = factor_.rows();
  const double* L = factor_.data();
  const Eigen::Index stride = factor_.outerStride();
  probe_.resize(size);
  signs_.resize(size);
  // z = M(L)⁻¹ e by columns (forward), w = M(L)⁻ᵀ e by dot products (backward);
  // every term is positive, so there is no cancellation to fear.
  double* z = probe_.data();
  double* w = signs_.data();
  for (Eigen::Index i = 0; i < size; ++i) z[i] = 1.0;
  for (Eigen::Index j = 0; j < size; ++j) {
    const double* column = L + j * stride;
    z[j] /= std::abs(column[j]);
    for (Eigen::Index i = j + 1; i < size; ++i) z[i] += std::abs(column[i]) * z[j];
  }
  for (Eigen::Index i = size - 1; i >= 0; --i) {
    const double* column = L + i * stride;
    double sum = 1.0;
    for (Eigen::Index j = i + 1; j < size; ++j) sum += std::abs(column[j]) * w[j];
    w[i] = sum / std::abs(column[i]);
  }
  const double inverse_inf = probe_.maxCoeff(), inverse_one = signs_.maxCoeff();
  return std::sqrt(gram_norm1() * inverse_inf * inverse_one);
}

double NormalEquations::condition_estimate() {
  return std::sqrt(gram_norm1() * inverse_norm1_estimate());
}

void NormalEquations::solve_with_factor(Eigen::Ref<Eigen::VectorXd> v) const {
  factor_.triangularView<Eigen::Lower>().solveInPlace(v);
  factor_.triangularView<Eigen::Lower>().transpose().solveInPlace(v);
}

void NormalEquations::solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                            Eigen::Ref<Eigen::VectorXd> dx) {
  if (wide_) {
    y_ = r;
    solve_with_factor(y_);
    dx.noalias() = jacobian_.transpose() * y_;
  } else {
    dx.noalias() = jacobian_.transpose() * r;
    solve_with_factor(dx);
  }
}

// Hager's ascent over the unit vectors with Higham's alternating-sign
// safeguard: the algorithm of LAPACK's dlacn2 and of Eigen's rcond(), which
// allocates. G⁻ᵀ = G⁻¹.
double NormalEquations::inverse_norm1_estimate() {
  const Eigen::Index size = factor_.rows();
  probe_.setConstant(size, 1.0 / static_cast<double>(size));
  solve_with_factor(probe_);
  double estimate = probe_.lpNorm<1>();
  if (size == 1) return estimate;

  Eigen::Index previous = -1;
  for (int iteration = 0; iteration < 4; ++iteration) {
    signs_ = (probe_.array() >= 0.0).select(Eigen::VectorXd::Ones(size), -1.0);
    solve_with_factor(signs_);
    Eigen::Index next = 0;
    signs_.cwiseAbs().maxCoeff(&next);
    if (next == previous) break;
    probe_.setUnit(size, next);
    solve_with_factor(probe_);
    const double candidate = probe_.lpNorm<1>();
    if (candidate <= estimate) break;
    estimate = candidate;
    previous = next;
  }
  for (Eigen::Index i = 0; i < size; ++i)
    probe_(i) = (i % 2 ? -1.0 : 1.0) *
                (1.0 + static_cast<double>(i) / static_cast<double>(size - 1));
  solve_with_factor(probe_);
  return std::max(estimate, 2.0 * probe_.lpNorm<1>() / (3.0 * static_cast<double>(size)));
}

}  // namespace tvsolve::detail
