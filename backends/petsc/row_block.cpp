#include "row_block.hpp"

#include "petsc_runtime.hpp"

#include <algorithm>

namespace tvsolve::petsc {

Eigen::Index RowBlock::local_column(Eigen::Index global) const {
  if (global >= layout.first_col && global < layout.first_col + own_cols)
    return global - layout.first_col;
  const auto at = std::lower_bound(layout.ghost_cols.begin(), layout.ghost_cols.end(), global);
  return own_cols + (at - layout.ghost_cols.begin());
}

RowBlock make_row_block(Eigen::Index global_rows, Eigen::Index global_cols,
                        Eigen::Index first_row, Eigen::Index rows, Eigen::Index first_col,
                        Eigen::Index own_cols,
                        const std::function<void(long, std::vector<long>&)>& columns) {
  RowBlock block;
  block.layout.global_rows = global_rows;
  block.layout.global_cols = global_cols;
  block.layout.first_row = first_row;
  block.layout.first_col = first_col;
  block.own_cols = own_cols;
  std::vector<std::pair<int, long>> entries;  // (local row, global column)
  std::vector<long> row_columns;
  for (Eigen::Index l = 0; l < rows; ++l) {
    columns(first_row + l, row_columns);
    for (long j : row_columns) entries.emplace_back(static_cast<int>(l), j);
  }
  std::vector<Eigen::Index>& ghosts = block.layout.ghost_cols;
  for (const auto& e : entries)
    if (e.second < first_col || e.second >= first_col + own_cols) ghosts.push_back(e.second);
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size());
  for (const auto& e : entries)
    triplets.emplace_back(e.first, block.local_column(e.second), 0.0);
  entries = {};
  block.pattern.resize(rows, own_cols + static_cast<Eigen::Index>(ghosts.size()));
  block.pattern.setFromTriplets(triplets.begin(), triplets.end());
  block.pattern.makeCompressed();
  return block;
}

Halo::Halo(const BlockLayout& layout, Eigen::Index own_cols) {
  const auto ghosts = static_cast<PetscInt>(layout.ghost_cols.size());
  check(VecCreateMPIWithArray(PETSC_COMM_WORLD, 1, static_cast<PetscInt>(own_cols),
                              static_cast<PetscInt>(layout.global_cols), nullptr, &x_),
        "VecCreateMPIWithArray");
  check(VecCreateSeq(PETSC_COMM_SELF, ghosts, &ghosts_), "VecCreateSeq");
  std::vector<PetscInt> from(layout.ghost_cols.begin(), layout.ghost_cols.end());
  IS is = nullptr;
  check(ISCreateGeneral(PETSC_COMM_SELF, ghosts, from.data(), PETSC_COPY_VALUES, &is),
        "ISCreateGeneral");
  const PetscErrorCode made = VecScatterCreate(x_, is, ghosts_, nullptr, &scatter_);
  ISDestroy(&is);
  check(made, "VecScatterCreate");
}

Halo::~Halo() {
  if (scatter_) VecScatterDestroy(&scatter_);
  if (ghosts_) VecDestroy(&ghosts_);
  if (x_) VecDestroy(&x_);
}

void Halo::exchange(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& x_ext) {
  check(VecPlaceArray(x_, x.data()), "VecPlaceArray");
  check(VecScatterBegin(scatter_, x_, ghosts_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(scatter_, x_, ghosts_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  check(VecResetArray(x_), "VecResetArray");
  x_ext.head(x.size()) = x;
  const PetscScalar* g = nullptr;
  check(VecGetArrayRead(ghosts_, &g), "VecGetArrayRead");
  std::copy(g, g + (x_ext.size() - x.size()), x_ext.data() + x.size());
  check(VecRestoreArrayRead(ghosts_, &g), "VecRestoreArrayRead");
}

}  // namespace tvsolve::petsc
