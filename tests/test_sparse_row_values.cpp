// SparseRowView's products from values already in row order (what cg uses since
// issue 22: J's values gathered once a sample, read in sequence at each product)
// give the bits of the products that read through source(): same terms, same order.
#include "tvsolve/sparse_products.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>

namespace {

using tvsolve::SparseRowView;

// A wide random sparse matrix with rows enough for the products' parallel loops.
Eigen::SparseMatrix<double> random_wide(int rows, int cols, int per_column, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> row(0, rows - 1);
  std::normal_distribution<double> value(0.0, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < cols; ++j)
    for (int e = 0; e < per_column; ++e) entries.emplace_back(row(gen), j, value(gen));
  Eigen::SparseMatrix<double> A(rows, cols);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST_CASE("row-ordered values give the bits of the products through source()", "[sparse][products]") {
  const int rows = 2 * static_cast<int>(tvsolve::kParallelFrom) + 17, cols = 2 * rows + 5;
  const Eigen::SparseMatrix<double> A = random_wide(rows, cols, 3, 22);
  const SparseRowView view(A);
  std::vector<double> row_values(static_cast<std::size_t>(A.nonZeros()));
  view.transpose_values(A, row_values.data());
  // transpose_values is Aᵀ in compressed column-major form: check it against Eigen's.
  const Eigen::SparseMatrix<double> At = A.transpose();
  REQUIRE(At.nonZeros() == A.nonZeros());
  CHECK(std::memcmp(At.valuePtr(), row_values.data(), sizeof(double) * row_values.size()) == 0);

  std::mt19937 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd x(cols), start(rows);
  for (int j = 0; j < cols; ++j) x[j] = normal(gen);
  for (int i = 0; i < rows; ++i) start[i] = normal(gen);

  Eigen::VectorXd through = start, ordered = start;
  view.multiply_add(A, x, through, -0.75);
  view.multiply_add_row_values(row_values.data(), x, ordered, -0.75);
  CHECK(same_bits(through, ordered));
  // And it is the product: against Eigen's, to rounding.
  const Eigen::VectorXd expected = start - 0.75 * (A * x);
  CHECK((ordered - expected).cwiseAbs().maxCoeff() <= 1e-12 * expected.cwiseAbs().maxCoeff());

  Eigen::VectorXd norms_through(rows), norms_ordered(rows);
  view.row_squared_norms(A, norms_through);
  view.row_squared_norms_row_values(row_values.data(), norms_ordered);
  CHECK(same_bits(norms_through, norms_ordered));
  Eigen::VectorXd dense_norms = Eigen::VectorXd::Zero(rows);
  for (int j = 0; j < cols; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      dense_norms[it.row()] += it.value() * it.value();
  CHECK((norms_ordered - dense_norms).cwiseAbs().maxCoeff() <= 1e-12 * dense_norms.maxCoeff());

  // Wrong sizes are refused, not read past.
  Eigen::VectorXd short_y(rows - 1);
  CHECK_THROWS_AS(view.multiply_add_row_values(row_values.data(), x, short_y), std::invalid_argument);
}
