#include "normal_equations.hpp"

#include "tile_threads.hpp"

#include <algorithm>
#include <cmath>

namespace tvsolve::detail {
namespace {

using Eigen::Index;

// Eigen's matrix products and triangular solves take their packing buffers
// from the stack up to EIGEN_STACK_ALLOCATION_LIMIT bytes and from the heap
// above it. Pieces of at most kTile × kDepth keep every buffer on the stack
// (at most kTile · kDepth doubles, 64 KB), whatever the size of J.
constexpr Index kTile = 64;
constexpr Index kDepth = 128;
static_assert(kTile * kDepth * sizeof(double) <= EIGEN_STACK_ALLOCATION_LIMIT,
              "the tiles must fit Eigen's stack buffers");
// Columns of J per piece of the product Jᵀ y, and of a matrix per piece of a copy.
constexpr Index kColumnBlock = 256;

// dst = src, by blocks of columns on `threads` threads (a copy is exact: any split will do).
void copy_by_columns(const Eigen::MatrixXd& src, Eigen::MatrixXd& dst, int threads) {
  if (threads <= 1) {
    dst = src;
    return;
  }
  dst.resize(src.rows(), src.cols());
  const Index blocks = (src.cols() + kColumnBlock - 1) / kColumnBlock;
  for_each_tile(blocks, threads, [&](Index b) {
    const Index c0 = b * kColumnBlock, cb = std::min(kColumnBlock, src.cols() - c0);
    dst.middleCols(c0, cb) = src.middleCols(c0, cb);
  });
}

// The lower triangle of G = J Jᵀ for a wide J of at most kSmallSize rows,
// G(i, j) = Σ_c J(i, c) J(j, c), two rows by two columns at a time: four sums
// kept in registers share each column's loads (0.6× the time of Eigen's gemm
// at 10 × 11, which packs its operands first and forms both triangles; 0.8× at 64).
void small_gram_of_rows(const Eigen::MatrixXd& J, Eigen::MatrixXd& gram) {
  const Index size = J.rows(), depth = J.cols();
  gram.resize(size, size);
  const double* a = J.data();
  const auto entry = [a, size, depth](Index i, Index j) {
    double sum = 0.0;
    for (Index c = 0; c < depth; ++c) sum += a[c * size + i] * a[c * size + j];
    return sum;
  };
  Index j = 0;
  for (; j + 2 <= size; j += 2) {
    double* first = gram.data() + j * size;
    double* second = first + size;
    Index i = j;
    for (; i + 2 <= size; i += 2) {
      double s00 = 0.0, s10 = 0.0, s01 = 0.0, s11 = 0.0;
      for (Index c = 0; c < depth; ++c) {
        const double* column = a + c * size;
        const double x0 = column[i], x1 = column[i + 1], y0 = column[j], y1 = column[j + 1];
        s00 += x0 * y0;
        s10 += x1 * y0;
        s01 += x0 * y1;
        s11 += x1 * y1;
      }
      first[i] = s00;
      first[i + 1] = s10;
      second[i] = s01;  // above the diagonal when i = j: not read
      second[i + 1] = s11;
    }
    if (i < size) {
      first[i] = entry(i, j);
      second[i] = entry(i, j + 1);
    }
  }
  if (j < size) gram(j, j) = entry(j, j);
}

// The lower triangle of G = X Xᵀ (X = J when wide, Jᵀ when tall), any size: what a symmetric
// rank update (selfadjointView<Lower>().rankUpdate) forms, by kTile × kTile tiles of the lower
// triangle, each the sum of its kDepth-deep products in one order, on `threads` threads.
// (Against Eigen's rankUpdate at 1000 × 1001, one thread, CPU time on a loaded machine: 0.6×
// its time portable, 0.5× with -march=native: its triangular product kernel is the slower.)
// Returns true when tiled, with column_sums(p, c) the sum of |G(r, c)| over the rows r of tile
// row p, taken from each tile as it is formed (the 1-norm of G then costs no pass over G).
template <class X>
bool form_lower_gram(const X& x, Eigen::MatrixXd& gram, Eigen::MatrixXd& column_sums,
                     int threads) {
  const Index size = x.rows(), depth = x.cols();
  gram.resize(size, size);
  if (static_cast<std::size_t>(size * depth) * sizeof(double) <= EIGEN_STACK_ALLOCATION_LIMIT) {
    // Small: one product, whose buffers (at most size · depth doubles) fit.
    // A full product, not a symmetric rank update: Eigen's rankUpdate
    // measured 2–4× slower at 10 × 11 and 200 × 220.
    gram.noalias() = x * x.transpose();
    return false;
  }
  const Index count = (size + kTile - 1) / kTile;
  column_sums.resize(count, size);
  for_each_tile(count * (count + 1) / 2, threads, [&](Index t) {
    Index i = 0, j = 0;
    lower_tile(count, t, i, j);
    const Index i0 = i * kTile, j0 = j * kTile;
    const Index ib = std::min(kTile, size - i0), jb = std::min(kTile, size - j0);
    if (i == j) gram.block(0, j0, j0, jb).setZero();  // the strict upper triangle: zero
    auto tile = gram.block(i0, j0, ib, jb);
    tile.setZero();
    for (Index k0 = 0; k0 < depth; k0 += kDepth) {
      const Index kb = std::min(kDepth, depth - k0);
      tile.noalias() += x.block(i0, k0, ib, kb) * x.block(j0, k0, jb, kb).transpose();
    }
    if (i == j) {
      // Column c of the diagonal tile: its entries from the diagonal down, and row c left of it.
      for (Index c = 0; c < jb; ++c)
        column_sums(j, j0 + c) =
            tile.col(c).tail(jb - c).cwiseAbs().sum() + tile.row(c).head(c).cwiseAbs().sum();
    } else {
      // Below the diagonal: the tile's columns are in G's columns j0…, its rows (by
      // symmetry, G's upper part) in G's columns i0….
      column_sums.row(i).segment(j0, jb) = tile.cwiseAbs().colwise().sum();
      column_sums.row(j).segment(i0, ib) = tile.cwiseAbs().rowwise().sum().transpose();
    }
  });
  return true;
}

// Cholesky (Crout's order) on the lower triangle of a small matrix, in
// place; false when it is not positive definite (a pivot ≤ 0 or NaN).
// Column j is L(j:, j) = (A(j:, j) − L(j:, :j) L(j, :j)ᵀ) / L(j, j), four rows
// at a time so that each L(j, p) is loaded once for four multiply-adds.
// Measured against Eigen's LLT: 0.8× its time at 10 × 10, 0.6× at 32 × 32.
// Beside the pivot's sum over row j of L, the same loop forms
// z = M(L)⁻¹ e (the condition bound): zⱼ = (1 + Σ_p |L(j, p)| z_p) / L(j, j).
bool small_cholesky_in_place(Eigen::MatrixXd& matrix, double* z) {
  const Index size = matrix.rows();
  double* a = matrix.data();
  for (Index j = 0; j < size; ++j) {
    double* column = a + j * size;
    double pivot = column[j];
    double comparison = 1.0;
    for (Index p = 0; p < j; ++p) {
      const double l = a[p * size + j];
      pivot -= l * l;
      comparison += std::abs(l) * z[p];
    }
    if (!(pivot > 0.0)) return false;
    pivot = std::sqrt(pivot);
    column[j] = pivot;
    const double inverse = 1.0 / pivot;
    z[j] = comparison * inverse;
    Index i = j + 1;
    for (; i + 4 <= size; i += 4) {
      double s0 = column[i], s1 = column[i + 1], s2 = column[i + 2], s3 = column[i + 3];
      for (Index p = 0; p < j; ++p) {
        const double* previous = a + p * size;
        const double l = previous[j];
        s0 -= previous[i] * l;
        s1 -= previous[i + 1] * l;
        s2 -= previous[i + 2] * l;
        s3 -= previous[i + 3] * l;
      }
      column[i] = s0 * inverse;
      column[i + 1] = s1 * inverse;
      column[i + 2] = s2 * inverse;
      column[i + 3] = s3 * inverse;
    }
    for (; i < size; ++i) {
      double sum = column[i];
      for (Index p = 0; p < j; ++p) sum -= a[p * size + i] * a[p * size + j];
      column[i] = sum * inverse;
    }
  }
  return true;
}

// L of a (lower triangle, in place); false when a is not positive definite.
// Small: Crout, above. Up to 2·kTile: Eigen's blocked LLT, whose panels are
// then at most 16 wide. Above: the same right-looking algorithm on tiles, the
// panel's tiles and the trailing update's on `threads` threads: each tile sees
// the same updates in the same order (k = 0, 1, …) on any number of threads.
bool cholesky_in_place(Eigen::MatrixXd& a, int threads) {
  const Index size = a.rows();
  if (size <= 2 * kTile) {
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a);
    return llt.info() == Eigen::Success;
  }
  for (Index k0 = 0; k0 < size; k0 += kTile) {
    const Index kb = std::min(kTile, size - k0);
    auto diagonal = a.block(k0, k0, kb, kb);
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(diagonal);
    if (llt.info() != Eigen::Success) return false;
    const Index next = k0 + kb;
    const Index count = (size - next + kTile - 1) / kTile;  // tiles below the diagonal block
    // The panel below: A21 ← A21 L11⁻ᵀ.
    for_each_tile(count, threads, [&](Index t) {
      const Index i0 = next + t * kTile, ib = std::min(kTile, size - i0);
      diagonal.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(
          a.block(i0, k0, ib, kb));
    });
    // The trailing lower triangle: A22 ← A22 − L21 L21ᵀ.
    for_each_tile(count * (count + 1) / 2, threads, [&](Index t) {
      Index i = 0, j = 0;
      lower_tile(count, t, i, j);
      const Index i0 = next + i * kTile, j0 = next + j * kTile;
      const Index ib = std::min(kTile, size - i0), jb = std::min(kTile, size - j0);
      a.block(i0, j0, ib, jb).noalias() -=
          a.block(i0, k0, ib, kb) * a.block(j0, k0, jb, kb).transpose();
    });
  }
  return true;
}

// out = Jᵀ v: for few rows, one dot product per column of J (contiguous),
// which beats the fixed costs of Eigen's transposed gemv. From kParallelSize
// rows on, by blocks of kColumnBlock columns on `threads` threads.
void multiply_transposed(const Eigen::MatrixXd& J, const Eigen::Ref<const Eigen::VectorXd>& v,
                         Eigen::Ref<Eigen::VectorXd> out, int threads) {
  const Index rows = J.rows();
  if (rows >= NormalEquations::kParallelSize) {
    const Index blocks = (J.cols() + kColumnBlock - 1) / kColumnBlock;
    for_each_tile(blocks, threads, [&](Index b) {
      const Index c0 = b * kColumnBlock, cb = std::min(kColumnBlock, J.cols() - c0);
      out.segment(c0, cb).noalias() = J.middleCols(c0, cb).transpose() * v;
    });
    return;
  }
  if (rows > NormalEquations::kSmallSize) {
    out.noalias() = J.transpose() * v;
    return;
  }
  const double* x = v.data();
  for (Index c = 0; c < J.cols(); ++c) {
    const double* column = J.data() + c * rows;
    double even = 0.0, odd = 0.0;
    Index i = 0;
    for (; i + 1 < rows; i += 2) {
      even += column[i] * x[i];
      odd += column[i + 1] * x[i + 1];
    }
    if (i < rows) even += column[i] * x[i];
    out[c] = even + odd;
  }
}

}  // namespace

void NormalEquations::form(const Eigen::MatrixXd& J) {
  wide_ = J.rows() <= J.cols();
  threads_ = std::min(J.rows(), J.cols()) >= kParallelSize ? dense_threads() : 1;
  copy_by_columns(J, jacobian_, threads_);
  tiled_ = false;
  if (wide_ && J.rows() <= kSmallSize)
    small_gram_of_rows(J, gram_);
  else if (wide_)
    tiled_ = form_lower_gram(J, gram_, column_sums_, threads_);
  else
    tiled_ = form_lower_gram(J.transpose(), gram_, column_sums_, threads_);
  factor_size_ = gram_.rows();
}

bool NormalEquations::factor(double shift) {
  copy_by_columns(gram_, factor_, threads_);
  factor_.diagonal().array() += shift;
  return factor_prepared();
}

bool NormalEquations::factor_in_place() {
  if (!tiled_) return factor(0.0);
  // Sized first, so that gram_ gets a buffer of its size back: the next form() allocates nothing.
  factor_.resize(gram_.rows(), gram_.cols());
  factor_.swap(gram_);
  return factor_prepared();
}

bool NormalEquations::factor_prepared() {
  const Index size = factor_.rows();
  // Every vector the checks use is sized here, with the factor: a check first
  // needed mid-run (the sharper bound, the estimate) then allocates nothing.
  comparison_.resize(size);
  signs_.resize(size);
  probe_.resize(size);
  if (size <= kSmallSize) {
    if (!small_cholesky_in_place(factor_, comparison_.data())) return false;
    inverse_diagonal_ = factor_.diagonal().cwiseInverse();
    return true;
  }
  if (!cholesky_in_place(factor_, threads_)) return false;
  inverse_diagonal_ = factor_.diagonal().cwiseInverse();
  // z = M(L)⁻¹ e by columns: every term is positive, no cancellation to fear.
  double* z = comparison_.data();
  const double* L = factor_.data();
  for (Index i = 0; i < size; ++i) z[i] = 1.0;
  for (Index j = 0; j < size; ++j) {
    const double* column = L + j * size;
    z[j] *= inverse_diagonal_[j];
    for (Index i = j + 1; i < size; ++i) z[i] += std::abs(column[i]) * z[j];
  }
  return true;
}

double NormalEquations::gram_norm1() const {
  if (tiled_) return column_sums_.colwise().sum().maxCoeff();  // rows in order: any thread count
  // Column j of G: its lower part, and row j left of the diagonal (= column j above it).
  const Index size = gram_.rows();
  double largest = 0.0;
  for (Index j = 0; j < size; ++j) {
    const double sum = gram_.col(j).tail(size - j).cwiseAbs().sum() +
                       gram_.row(j).head(j).cwiseAbs().sum();
    largest = std::max(largest, sum);
  }
  return largest;
}

double NormalEquations::condition_bound() const {
  const double trace = factor_.diagonal().squaredNorm();  // trace(G) = ‖L‖_F² ≥ ‖L‖₂²
  return std::sqrt(trace * static_cast<double>(factor_.rows())) * comparison_.maxCoeff();
}

double NormalEquations::sharper_condition_bound() {
  const Index size = factor_.rows();
  const double* L = factor_.data();
  const double* inverse = inverse_diagonal_.data();
  // w = M(L)⁻ᵀ e by dot products with the columns of L, backwards.
  double* w = signs_.data();
  for (Index i = size - 1; i >= 0; --i) {
    const double* column = L + i * size;
    double even = 1.0, odd = 0.0;  // two chains of additions, not one
    Index j = i + 1;
    for (; j + 1 < size; j += 2) {
      even += std::abs(column[j]) * w[j];
      odd += std::abs(column[j + 1]) * w[j + 1];
    }
    if (j < size) even += std::abs(column[j]) * w[j];
    w[i] = (even + odd) * inverse[i];
  }
  const double trace = factor_.diagonal().squaredNorm();
  return std::sqrt(trace * comparison_.maxCoeff() * signs_.maxCoeff());
}

double NormalEquations::condition_estimate() {
  return std::sqrt(gram_norm1() * inverse_norm1_estimate());
}

void NormalEquations::solve_with_factor(Eigen::Ref<Eigen::VectorXd> v) const {
  const Index size = factor_.rows();
  if (size > kSmallSize) {
    factor_.triangularView<Eigen::Lower>().solveInPlace(v);
    factor_.triangularView<Eigen::Lower>().transpose().solveInPlace(v);
    return;
  }
  const double* L = factor_.data();
  const double* inverse = inverse_diagonal_.data();
  double* x = v.data();
  for (Index j = 0; j < size; ++j) {  // L y = v, by columns
    const double* column = L + j * size;
    x[j] *= inverse[j];
    for (Index i = j + 1; i < size; ++i) x[i] -= column[i] * x[j];
  }
  for (Index i = size - 1; i >= 0; --i) {  // Lᵀ x = y, by dot products with the columns
    const double* column = L + i * size;
    double sum = x[i];
    for (Index j = i + 1; j < size; ++j) sum -= column[j] * x[j];
    x[i] = sum * inverse[i];
  }
}

void NormalEquations::solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                            Eigen::Ref<Eigen::VectorXd> dx) {
  if (wide_) {
    y_ = r;
    solve_with_factor(y_);
    multiply_transposed(jacobian_, y_, dx, threads_);
  } else {
    multiply_transposed(jacobian_, r, dx, threads_);
    solve_with_factor(dx);
  }
}

// Hager's ascent over the unit vectors with Higham's alternating-sign
// safeguard: the algorithm of LAPACK's dlacn2 and of Eigen's rcond(), which
// allocates. G⁻ᵀ = G⁻¹.
double NormalEquations::inverse_norm1_estimate() {
  const Index size = factor_.rows();
  probe_.setConstant(size, 1.0 / static_cast<double>(size));
  solve_with_factor(probe_);
  double estimate = probe_.lpNorm<1>();
  if (size == 1) return estimate;

  Index previous = -1;
  for (int iteration = 0; iteration < 4; ++iteration) {
    signs_ = (probe_.array() >= 0.0).select(Eigen::VectorXd::Ones(size), -1.0);
    solve_with_factor(signs_);
    Index next = 0;
    signs_.cwiseAbs().maxCoeff(&next);
    if (next == previous) break;
    probe_.setUnit(size, next);
    solve_with_factor(probe_);
    const double candidate = probe_.lpNorm<1>();
    if (candidate <= estimate) break;
    estimate = candidate;
    previous = next;
  }
  for (Index i = 0; i < size; ++i)
    probe_(i) = (i % 2 ? -1.0 : 1.0) *
                (1.0 + static_cast<double>(i) / static_cast<double>(size - 1));
  solve_with_factor(probe_);
  return std::max(estimate, 2.0 * probe_.lpNorm<1>() / (3.0 * static_cast<double>(size)));
}

}  // namespace tvsolve::detail
