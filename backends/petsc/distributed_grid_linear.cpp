// grid-linear spread over the ranks of PETSC_COMM_WORLD (backends/petsc.hpp).
//
// Rank r owns a block of grid nodes: the equations of those nodes and, in the
// node-major numbering, the unknowns of those nodes (their edges), so that its
// rows read few unknowns of other ranks (the ghosts: one grid layer at each end
// of the block). It evaluates its rows of f, f_t and J from the same formulas
// as the whole problem (GridLinearSystem::coefficient, ::exact), and holds
// nothing of the size of the whole: its block of J, Ṗ, x and x*, and the ghosts.
#include "petsc_runtime.hpp"
#include "row_block.hpp"

#include "tvsolve/backends/petsc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace tvsolve {

namespace {

// Per run: the halo exchange of x, Ṗ on the local pattern, the local vectors.
struct DistributedWorkspace final : ProblemWorkspace {
  DistributedWorkspace(const BlockLayout& layout, Eigen::Index own) : halo(layout, own) {}
  petsc::Halo halo;
  Eigen::SparseMatrix<double> P_dot;
  Eigen::VectorXd x_ext, exact_ext;  // own columns, then ghosts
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
  const ProcessGroup group = petsc::world();
  const int rank = group.rank, ranks = group.size;
  const long m = whole_.rows(), nodes = whole_.nodes();
  if (m < ranks)
    throw std::invalid_argument("grid-linear: " + std::to_string(m) + " equations cannot be "
                                "spread over " + std::to_string(ranks) + " ranks");
  // Rank r's nodes: its rows' nodes; the nodes past the last equation go to the last rank.
  const petsc::Split rows = petsc::even_split(m, rank, ranks);
  const long node_end = rank == ranks - 1 ? nodes : rows.first + rows.count;
  first_row_ = rows.first;
  const long first_col = whole_.node_major_first(rows.first);
  own_cols_ = whole_.node_major_first(node_end) - first_col;

  // The rows' columns, node-major; those of other ranks are the ghosts.
  petsc::RowBlock block = petsc::make_row_block(
      m, whole_.cols(), rows.first, rows.count, first_col, own_cols_,
      [this](long i, std::vector<long>& out) {
        whole_.row_columns(i, out);
        for (long& j : out) j = whole_.to_node_major(j);
      });
  BlockLayout layout = std::move(block.layout);
  pattern_ = std::move(block.pattern);
  column_.resize(static_cast<std::size_t>(pattern_.cols()));
  for (Eigen::Index c = 0; c < own_cols_; ++c)
    column_[static_cast<std::size_t>(c)] = whole_.from_node_major(first_col + c);
  for (std::size_t g = 0; g < layout.ghost_cols.size(); ++g)
    column_[static_cast<std::size_t>(own_cols_) + g] = whole_.from_node_major(layout.ghost_cols[g]);
  entry_row_.assign(pattern_.innerIndexPtr(), pattern_.innerIndexPtr() + pattern_.nonZeros());
  distribution_ = std::make_unique<petsc::MpiDistribution>(PETSC_COMM_WORLD, std::move(layout));
}

std::string DistributedGridLinear::name() const {
  return whole_.name() + " on " + std::to_string(distribution_->ranks()) + " ranks";
}

std::unique_ptr<ProblemWorkspace> DistributedGridLinear::make_workspace() const {
  auto ws = std::make_unique<DistributedWorkspace>(distribution_->layout(), own_cols_);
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
  ws->halo.exchange(x, ws->x_ext);  // x at the ghosts, from the ranks that own them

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
