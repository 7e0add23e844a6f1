#include "tvsolve/sparse_products.hpp"
#include "tvsolve/parallel_for.hpp"

#include <stdexcept>

namespace tvsolve {

SparseRowView::SparseRowView(const Eigen::SparseMatrix<double>& pattern) {
  if (!pattern.isCompressed())
    throw std::invalid_argument("SparseRowView: the pattern must be compressed");
  build(pattern.rows(), pattern.cols(), pattern.outerIndexPtr(), pattern.innerIndexPtr(),
        static_cast<std::size_t>(pattern.nonZeros()));
}

SparseRowView::SparseRowView(const SparsityPattern& pattern) {
  build(pattern.rows(), pattern.cols(), pattern.column_starts().data(),
        pattern.row_indices().data(), pattern.row_indices().size());
}

void SparseRowView::build(Eigen::Index rows, Eigen::Index cols, const int* outer,
                          const int* inner, std::size_t nnz) {
  rows_ = rows;
  cols_ = cols;
  // A counting sort by row; columns are visited in order, so each row's
  // columns come out ascending.
  start_.assign(static_cast<std::size_t>(rows_) + 1, 0);
  for (std::size_t k = 0; k < nnz; ++k) ++start_[static_cast<std::size_t>(inner[k]) + 1];
  for (Eigen::Index i = 0; i < rows_; ++i) start_[i + 1] += start_[i];
  column_.resize(nnz);
  source_.resize(nnz);
  std::vector<int> next(start_.begin(), start_.end() - 1);
  for (int j = 0; j < cols_; ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int at = next[inner[k]]++;
      column_[at] = j;
      source_[at] = k;
    }
}

// value(k): the k-th entry of A in row order.
template <class Value, class Combine>
void SparseRowView::by_rows(Value value, const Eigen::Ref<const Eigen::VectorXd>& x,
                            Eigen::Ref<Eigen::VectorXd> y, Combine combine) const {
  if (x.size() != cols_ || y.size() != rows_)
    throw std::invalid_argument("SparseRowView: sizes do not match the view's pattern");
  const int* start = start_.data();
  const int* column = column_.data();
  const double* in = x.data();
  double* out = y.data();
  const auto rows = static_cast<long>(rows_);
  parallel_for(rows, [&](long i) {
    double sum = 0.0;
    for (int k = start[i]; k < start[i + 1]; ++k) sum += value(k) * in[column[k]];
    out[i] = combine(sum, out[i]);
  });
}

template <class Combine>
void SparseRowView::by_rows(const Eigen::SparseMatrix<double>& A,
                            const Eigen::Ref<const Eigen::VectorXd>& x,
                            Eigen::Ref<Eigen::VectorXd> y, Combine combine) const {
  if (A.rows() != rows_ || A.cols() != cols_ || A.nonZeros() != nonzeros())
    throw std::invalid_argument("SparseRowView: sizes do not match the view's pattern");
  const double* values = A.valuePtr();
  const int* source = source_.data();
  by_rows([values, source](int k) { return values[source[k]]; }, x, y, combine);
}

template <class Value>
void SparseRowView::squared_norms(Value value, Eigen::Ref<Eigen::VectorXd> out) const {
  if (out.size() != rows_)
    throw std::invalid_argument("SparseRowView: sizes do not match the view's pattern");
  const int* start = start_.data();
  const auto rows = static_cast<long>(rows_);
  parallel_for(rows, [&](long i) {
    double sum = 0.0;
    for (int k = start[i]; k < start[i + 1]; ++k) sum += value(k) * value(k);
    out[i] = sum;
  });
}

void SparseRowView::multiply_add_row_values(const double* row_values,
                                            const Eigen::Ref<const Eigen::VectorXd>& x,
                                            Eigen::Ref<Eigen::VectorXd> y, double alpha) const {
  by_rows([row_values](int k) { return row_values[k]; }, x, y,
          [alpha](double sum, double old) { return old + alpha * sum; });
}

void SparseRowView::row_squared_norms_row_values(const double* row_values,
                                                 Eigen::Ref<Eigen::VectorXd> out) const {
  squared_norms([row_values](int k) { return row_values[k]; }, out);
}

void SparseRowView::multiply(const Eigen::SparseMatrix<double>& A,
                             const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> y) const {
  by_rows(A, x, y, [](double sum, double) { return sum; });
}

void SparseRowView::multiply_add(const Eigen::SparseMatrix<double>& A,
                                 const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> y, double alpha) const {
  by_rows(A, x, y, [alpha](double sum, double old) { return old + alpha * sum; });
}

void SparseRowView::multiply_minus(const Eigen::SparseMatrix<double>& A,
                                   const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::VectorXd> y) const {
  by_rows(A, x, y, [](double sum, double old) { return sum - old; });
}

void SparseRowView::row_squared_norms(const Eigen::SparseMatrix<double>& A,
                                      Eigen::Ref<Eigen::VectorXd> out) const {
  if (A.nonZeros() != nonzeros())
    throw std::invalid_argument("SparseRowView: sizes do not match the view's pattern");
  const double* values = A.valuePtr();
  const int* source = source_.data();
  squared_norms([values, source](int k) { return values[source[k]]; }, out);
}

void SparseRowView::transpose_values(const Eigen::SparseMatrix<double>& A, double* out) const {
  if (A.nonZeros() != nonzeros())
    throw std::invalid_argument("SparseRowView: the matrix does not have the view's pattern");
  const double* values = A.valuePtr();
  const int* source = source_.data();
  const auto nnz = static_cast<long>(source_.size());
  parallel_for(nnz, [&](long k) { out[k] = values[source[k]]; });
}

namespace {

template <class Combine>
void by_columns(const Eigen::SparseMatrix<double>& A, const Eigen::Ref<const Eigen::VectorXd>& v,
                Eigen::Ref<Eigen::VectorXd> y, Combine combine) {
  if (!A.isCompressed() || v.size() != A.rows() || y.size() != A.cols())
    throw std::invalid_argument("multiply_transpose: A must be compressed, v of size rows(A), "
                                "y of size cols(A)");
  const double* values = A.valuePtr();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* in = v.data();
  double* out = y.data();
  const auto cols = static_cast<long>(A.cols());
  parallel_for(cols, [&](long j) {
    double sum = 0.0;
    for (int k = outer[j]; k < outer[j + 1]; ++k) sum += values[k] * in[inner[k]];
    out[j] = combine(sum, out[j]);
  });
}

}  // namespace

void multiply_transpose(const Eigen::SparseMatrix<double>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> y) {
  by_columns(A, v, y, [](double sum, double) { return sum; });
}

void multiply_transpose_add(const Eigen::SparseMatrix<double>& A,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            Eigen::Ref<Eigen::VectorXd> y, double alpha) {
  by_columns(A, v, y, [alpha](double sum, double old) { return old + alpha * sum; });
}

}  // namespace tvsolve
