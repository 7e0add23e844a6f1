// grid-linear spread over the ranks of PETSC_COMM_WORLD (backends/petsc.hpp).
//
// Rank r owns a block of grid nodes: the equations of those nodes and, in the
// node-major numbering, the unknowns of those nodes (their edges), so that its
// rows read few unknowns of other ranks (the ghosts: one grid layer at each end
// of the block). It evaluates its rows of f, f_t and J from the same formulas
// as the whole problem (GridLinearSystem::coefficient, ::exact), and holds
// nothing of the size of the whole: its block of J, Ṗ, x and x*, and the ghosts.
#include "petsc_runtime.hpp"

#include "tvsolve/backends/petsc.hpp"

#include <petscvec.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace tvsolve {

namespace {

using petsc::check;

// Per run: the halo exchange of x (a VecScatter from the ranks' blocks to this
// rank's ghosts), Ṗ on the local pattern, and the local vectors it works on.
struct DistributedWorkspace final : ProblemWorkspace {
  Vec x = nullptr;       // the ranks' x, this rank's block in place (VecPlaceArray)
  Vec ghosts = nullptr;  // x at this rank's ghost columns
  VecScatter scatter = nullptr;
  Eigen::SparseMatrix<double> P_dot;
  Eigen::VectorXd x_ext, exact_ext;  // own columns, then ghosts
  ~DistributedWorkspace() override {
    if (scatter) VecScatterDestroy(&scatter);
    if (ghosts) VecDestroy(&ghosts);
    if (x) VecDestroy(&x);
  }
};

class DistributedGridLinear final : public Problem {
 public:
  explicit DistributedGridLinear(const GridLinearOptions& options);

  std::string name() const override;
  int rows() const override { return static_cast<int>(pattern_.rows()); }
  int cols() const override { return static_cast<int>(own_cols_); }
  JacobianStorage storage() const override { return JacobianStorage::Sparse; }
  Eigen::SparseMatrix<double> jacobian_pattern() const override { return pattern_; }
  const Distribution* distribution() const override { return distribution_.get(); }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override;
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override;
  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override;

 private:
  template <class Value>
  void fill(Eigen::SparseMatrix<double>& out, Value value) const;
  void fill_exact(double t, bool derivative, Eigen::VectorXd& out) const;

  GridLinearSystem whole_;  // the formulas and the sizes; it stores nothing of size n
  std::unique_ptr<petsc::MpiDistribution> distribution_;
  Eigen::Index first_row_ = 0, own_cols_ = 0;
  Eigen::SparseMatrix<double> pattern_;  // local rows x (own columns, ghosts)
  std::vector<long> column_;             // each local column's index in whole_'s numbering
  std::vector<int> entry_row_;           // each pattern entry's local row (CSC order)
};

DistributedGridLinear::DistributedGridLinear(const GridLinearOptions& options) : whole_(options) {
  petsc::ensure_initialized();
  int rank = 0, ranks = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
  const long m = whole_.rows(), nodes = whole_.nodes();
  if (m < ranks)
    throw std::invalid_argument("grid-linear: " + std::to_string(m) + " equations cannot be "
                                "spread over " + std::to_string(ranks) + " ranks");
  // Rank r's nodes: its rows' nodes; the nodes past the last equation go to the last rank.
  const petsc::Split rows = petsc::even_split(m, rank, ranks);
  const long node_end = rank == ranks - 1 ? nodes : rows.first + rows.count;
  BlockLayout layout;
  layout.global_rows = m;
  layout.global_cols = whole_.cols();
  layout.first_row = first_row_ = rows.first;
  layout.first_col = whole_.node_major_first(rows.first);
  own_cols_ = whole_.node_major_first(node_end) - layout.first_col;

  // The rows' columns, node-major; those of other ranks are the ghosts.
  struct Triplet {
    int row;
    long column;  // node-major
  };
  std::vector<Triplet> entries;
  std::vector<long> row_columns;
  for (long l = 0; l < rows.count; ++l) {
    whole_.row_columns(rows.first + l, row_columns);
    for (long j : row_columns)
      entries.push_back({static_cast<int>(l), whole_.to_node_major(j)});
  }
  const long own_begin = layout.first_col, own_end = own_begin + own_cols_;
  for (const Triplet& e : entries)
    if (e.column < own_begin || e.column >= own_end) layout.ghost_cols.push_back(e.column);
  std::sort(layout.ghost_cols.begin(), layout.ghost_cols.end());
  layout.ghost_cols.erase(std::unique(layout.ghost_cols.begin(), layout.ghost_cols.end()),
                          layout.ghost_cols.end());
  const auto local_column = [&](long g) -> Eigen::Index {
    if (g >= own_begin && g < own_end) return g - own_begin;
    const auto at = std::lower_bound(layout.ghost_cols.begin(), layout.ghost_cols.end(), g);
    return own_cols_ + (at - layout.ghost_cols.begin());
  };
  const Eigen::Index local_cols = own_cols_ + static_cast<Eigen::Index>(layout.ghost_cols.size());
  column_.resize(static_cast<std::size_t>(local_cols));
  for (Eigen::Index c = 0; c < own_cols_; ++c)
    column_[static_cast<std::size_t>(c)] = whole_.from_node_major(own_begin + c);
  for (std::size_t g = 0; g < layout.ghost_cols.size(); ++g)
    column_[static_cast<std::size_t>(own_cols_) + g] = whole_.from_node_major(layout.ghost_cols[g]);

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size());
  for (const Triplet& e : entries) triplets.emplace_back(e.row, local_column(e.column), 0.0);
  entries = {};
  pattern_.resize(rows.count, local_cols);
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();
  entry_row_.assign(pattern_.innerIndexPtr(), pattern_.innerIndexPtr() + pattern_.nonZeros());
  distribution_ = std::make_unique<petsc::MpiDistribution>(PETSC_COMM_WORLD, std::move(layout));
}

std::string DistributedGridLinear::name() const {
  return whole_.name() + " on " + std::to_string(distribution_->ranks()) + " ranks";
}

std::unique_ptr<ProblemWorkspace> DistributedGridLinear::make_workspace() const {
  auto ws = std::make_unique<DistributedWorkspace>();
  const BlockLayout& layout = distribution_->layout();
  const auto ghosts = static_cast<PetscInt>(layout.ghost_cols.size());
  check(VecCreateMPIWithArray(PETSC_COMM_WORLD, 1, static_cast<PetscInt>(own_cols_),
                              static_cast<PetscInt>(layout.global_cols), nullptr, &ws->x),
        "VecCreateMPIWithArray");
  check(VecCreateSeq(PETSC_COMM_SELF, ghosts, &ws->ghosts), "VecCreateSeq");
  std::vector<PetscInt> from(layout.ghost_cols.begin(), layout.ghost_cols.end());
  IS is = nullptr;
  check(ISCreateGeneral(PETSC_COMM_SELF, ghosts, from.data(), PETSC_COPY_VALUES, &is),
        "ISCreateGeneral");
  const PetscErrorCode made = VecScatterCreate(ws->x, is, ws->ghosts, nullptr, &ws->scatter);
  ISDestroy(&is);
  check(made, "VecScatterCreate");
  ws->P_dot = pattern_;
  ws->x_ext.setZero(pattern_.cols());
  ws->exact_ext.setZero(pattern_.cols());
  return ws;
}

template <class Value>
void DistributedGridLinear::fill(Eigen::SparseMatrix<double>& out, Value value) const {
  const int* outer = out.outerIndexPtr();
  double* values = out.valuePtr();
  const long cols = out.cols();
  for (long c = 0; c < cols; ++c)
    for (int k = outer[c]; k < outer[c + 1]; ++k)
      values[k] = value(first_row_ + entry_row_[static_cast<std::size_t>(k)],
                        column_[static_cast<std::size_t>(c)]);
}

void DistributedGridLinear::fill_exact(double t, bool derivative, Eigen::VectorXd& out) const {
  const double s = std::sin(t), c = std::cos(t);
  for (Eigen::Index k = 0; k < out.size(); ++k)
    out[k] = whole_.exact(column_[static_cast<std::size_t>(k)], s, c, derivative);
}

void DistributedGridLinear::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t,
                                     const EvalRequest& request, Evaluation& out) const {
  auto* ws = workspace_as<DistributedWorkspace>(out.workspace.get());
  if (ws == nullptr) throw std::logic_error(name() + ": evaluation was not prepared for it");
  // x at the ghosts, from the ranks that own them (collective).
  check(VecPlaceArray(ws->x, x.data()), "VecPlaceArray");
  check(VecScatterBegin(ws->scatter, ws->x, ws->ghosts, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterBegin");
  check(VecScatterEnd(ws->scatter, ws->x, ws->ghosts, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterEnd");
  check(VecResetArray(ws->x), "VecResetArray");
  ws->x_ext.head(own_cols_) = x;
  const PetscScalar* g = nullptr;
  check(VecGetArrayRead(ws->ghosts, &g), "VecGetArrayRead");
  std::copy(g, g + (ws->x_ext.size() - own_cols_), ws->x_ext.data() + own_cols_);
  check(VecRestoreArrayRead(ws->ghosts, &g), "VecRestoreArrayRead");

  // f = P x − q with q = P x*, as the whole problem forms it.
  const double s = std::sin(t), c = std::cos(t);
  Eigen::SparseMatrix<double>& P = out.J_f_x_sparse;
  fill(P, [&](long i, long j) { return whole_.coefficient(i, j, s, c, false); });
  fill_exact(t, false, ws->exact_ext);
  out.f.noalias() = P * ws->x_ext;
  out.f.noalias() -= P * ws->exact_ext;
  if (request.time_derivative) {  // f_t = Ṗ x − q̇, q̇ = Ṗ x* + P ẋ*
    fill(ws->P_dot, [&](long i, long j) { return whole_.coefficient(i, j, s, c, true); });
    out.f_t.noalias() = ws->P_dot * ws->x_ext;
    out.f_t.noalias() -= ws->P_dot * ws->exact_ext;
    fill_exact(t, true, ws->exact_ext);
    out.f_t.noalias() -= P * ws->exact_ext;
  }
}

Eigen::VectorXd DistributedGridLinear::exact_solution(double t) const {
  Eigen::VectorXd all(pattern_.cols());
  fill_exact(t, false, all);
  return all.head(own_cols_);
}

}  // namespace

std::unique_ptr<Problem> make_distributed_grid_linear(const GridLinearOptions& options) {
  return std::make_unique<DistributedGridLinear>(options);
}

}  // namespace tvsolve
