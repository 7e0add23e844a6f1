// What every problem spread over the ranks needs (distributed_grid_linear.cpp,
// distributed_bratu.cpp): the rank's block of the pattern with its ghost columns,
// and the exchange of x at those ghosts before each evaluation.
#pragma once

#include "tvsolve/distribution.hpp"

#include <Eigen/SparseCore>
#include <petscvec.h>

#include <functional>
#include <vector>

namespace tvsolve::petsc {

// Rows [first_row, first_row + rows) of a global_rows x global_cols system whose
// own columns are [first_col, first_col + own_cols); columns(i, out) gives row i's
// global columns. The pattern has the rows, the own columns, then the ghosts.
struct RowBlock {
  BlockLayout layout;
  Eigen::Index own_cols = 0;
  Eigen::SparseMatrix<double> pattern;
  // The pattern's local column of a global one (own or ghost).
  Eigen::Index local_column(Eigen::Index global) const;
};
RowBlock make_row_block(Eigen::Index global_rows, Eigen::Index global_cols,
                        Eigen::Index first_row, Eigen::Index rows, Eigen::Index first_col,
                        Eigen::Index own_cols,
                        const std::function<void(long, std::vector<long>&)>& columns);

// x at this rank's ghosts, from the ranks that own them: a VecScatter made once per run.
class Halo {
 public:
  Halo(const BlockLayout& layout, Eigen::Index own_cols);
  ~Halo();
  Halo(const Halo&) = delete;
  Halo& operator=(const Halo&) = delete;
  // x_ext = [x; x at the ghosts]. Collective: every rank calls it together.
  void exchange(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& x_ext);

 private:
  Vec x_ = nullptr, ghosts_ = nullptr;
  VecScatter scatter_ = nullptr;
};

}  // namespace tvsolve::petsc
