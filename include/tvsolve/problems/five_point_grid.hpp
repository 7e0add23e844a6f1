// What the two Bratu problems share: the s x s interior points of the unit square as unknowns
// and equations (s = round(√n), at least 2; spacing h = 1/(s + 1); node i at column i % s, row
// i / s), and the 5-point pattern of J on them.
#pragma once

#include "tvsolve/problem.hpp"

#include <string>

namespace tvsolve {

class FivePointGridProblem : public Problem {
 public:
  int rows() const override { return static_cast<int>(nodes_); }
  int cols() const override { return static_cast<int>(nodes_); }
  JacobianStorage storage() const override { return JacobianStorage::Sparse; }
  // Column j: rows j − s, j − 1, j, j + 1, j + s, those inside the grid, ascending.
  Eigen::SparseMatrix<double> jacobian_pattern() const override;

  int side() const { return side_; }
  double spacing() const { return h_; }

 protected:
  // Throws std::invalid_argument naming `problem` where the grid's J would pass the memory limit.
  FivePointGridProblem(const std::string& problem, long n);

  int side_ = 0;
  long nodes_ = 0;
  double h_ = 0.0;
};

}  // namespace tvsolve
