#include "tvsolve/problems/five_point_grid.hpp"

#include "sizing.hpp"

#include <algorithm>
#include <cmath>

namespace tvsolve {

FivePointGridProblem::FivePointGridProblem(const std::string& problem, long n) {
  const double side = std::max(2.0, std::round(std::sqrt(static_cast<double>(n))));
  const double nodes = side * side;
  sparse_problems::check_size(problem, "n = " + std::to_string(n), nodes, nodes, 5 * nodes);
  side_ = static_cast<int>(side);
  nodes_ = static_cast<long>(nodes);
  h_ = 1.0 / (side + 1.0);
}

Eigen::SparseMatrix<double> FivePointGridProblem::jacobian_pattern() const {
  const long n = nodes_, s = side_;
  Eigen::SparseMatrix<double> J(n, n);
  long count = 0;
  for (long j = 0; j < n; ++j) count += 1 + (j % s > 0) + (j % s < s - 1) + (j / s > 0) + (j / s < s - 1);
  J.resizeNonZeros(static_cast<Eigen::Index>(count));
  int* outer = J.outerIndexPtr();
  int* inner = J.innerIndexPtr();
  int k = 0;
  for (long j = 0; j < n; ++j) {
    outer[j] = k;
    const long a = j % s, b = j / s;
    if (b > 0) inner[k++] = static_cast<int>(j - s);
    if (a > 0) inner[k++] = static_cast<int>(j - 1);
    inner[k++] = static_cast<int>(j);
    if (a < s - 1) inner[k++] = static_cast<int>(j + 1);
    if (b < s - 1) inner[k++] = static_cast<int>(j + s);
  }
  outer[n] = k;
  std::fill(J.valuePtr(), J.valuePtr() + k, 0.0);
  return J;
}

}  // namespace tvsolve
