// Products with a column-major sparse matrix A of fixed pattern that run in
// parallel (OpenMP) and give the same bits on any number of threads: every
// entry of a result is summed by one thread, over its terms in index order.
//
// A v runs over rows, which column-major storage does not give; SparseRowView
// holds the row structure of the pattern (built once, O(nnz) integers) and
// reads the values where they are, so a product costs no copy of A. Aᵀ v runs
// over columns and needs nothing.
#pragma once

#include "tvsolve/sparse_pattern.hpp"

#include <Eigen/SparseCore>

#include <vector>

namespace tvsolve {

// Loops shorter than this run on one thread (parallel_for, internal/tvsolve/parallel_for.hpp):
// a parallel region costs more than it saves there, and far more on a machine busy with other
// work. The result is the same either way.
constexpr long kParallelFrom = 20000;

class SparseRowView {
 public:
  SparseRowView() = default;
  // The rows of `pattern` (compressed; its values are not read).
  explicit SparseRowView(const Eigen::SparseMatrix<double>& pattern);
  explicit SparseRowView(const SparsityPattern& pattern);

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  Eigen::Index nonzeros() const { return static_cast<Eigen::Index>(column_.size()); }

  // A must have the pattern the view was built from (sizes are checked, the
  // rest would be O(nnz)); x and y must not overlap.
  // y = A x.
  void multiply(const Eigen::SparseMatrix<double>& A, const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> y) const;
  // y += alpha A x.
  void multiply_add(const Eigen::SparseMatrix<double>& A,
                    const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
                    double alpha = 1.0) const;
  // y = A x − y.
  void multiply_minus(const Eigen::SparseMatrix<double>& A,
                      const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> y) const;

  // out_i = Σ_j A_ij², the diagonal of A Aᵀ.
  void row_squared_norms(const Eigen::SparseMatrix<double>& A, Eigen::Ref<Eigen::VectorXd> out) const;

  // The values of A in row order: with row_starts() and column_indices() they
  // are Aᵀ in column-major (compressed) form. `out` has nonzeros() entries.
  void transpose_values(const Eigen::SparseMatrix<double>& A, double* out) const;
  const std::vector<int>& row_starts() const { return start_; }       // rows + 1
  const std::vector<int>& column_indices() const { return column_; }  // nnz, ascending in each row
  // Position in A's value array of the k-th entry in row order.
  const std::vector<int>& source() const { return source_; }

  // The same products from A's values already in row order (transpose_values,
  // nonzeros() of them): read in sequence rather than through source(), which
  // saves a gather and an index array per product when A is applied many
  // times a sample (cg). The same terms in the same order: the same bits.
  // y += alpha A x.
  void multiply_add_row_values(const double* row_values, const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> y, double alpha = 1.0) const;
  // out_i = Σ_j A_ij².
  void row_squared_norms_row_values(const double* row_values, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  void build(Eigen::Index rows, Eigen::Index cols, const int* outer, const int* inner,
             std::size_t nnz);
  template <class Value, class Combine>
  void by_rows(Value value, const Eigen::Ref<const Eigen::VectorXd>& x,
               Eigen::Ref<Eigen::VectorXd> y, Combine combine) const;
  template <class Combine>
  void by_rows(const Eigen::SparseMatrix<double>& A, const Eigen::Ref<const Eigen::VectorXd>& x,
               Eigen::Ref<Eigen::VectorXd> y, Combine combine) const;
  template <class Value>
  void squared_norms(Value value, Eigen::Ref<Eigen::VectorXd> out) const;

  Eigen::Index rows_ = 0, cols_ = 0;
  std::vector<int> start_, column_, source_;
};

// y = Aᵀ v, in parallel over the columns of A (compressed; v and y must not overlap).
void multiply_transpose(const Eigen::SparseMatrix<double>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> y);
// y += alpha Aᵀ v.
void multiply_transpose_add(const Eigen::SparseMatrix<double>& A,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            Eigen::Ref<Eigen::VectorXd> y, double alpha = 1.0);

}  // namespace tvsolve
