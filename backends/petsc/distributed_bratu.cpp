// bratu spread over the ranks of PETSC_COMM_WORLD (backends/petsc.hpp): rank r
// owns an even block of the grid's points, as equations and as unknowns (bratu is
// square and numbers both alike), and reads the points of the grid rows just
// above and below its block (the ghosts). Each row is BratuProblem::row, the same
// function the one-process problem evaluates.
#include "petsc_runtime.hpp"
#include "row_block.hpp"

#include "tvsolve/backends/petsc.hpp"

#include <algorithm>
#include <stdexcept>

namespace tvsolve {

namespace {

struct BratuWorkspace final : ProblemWorkspace {
  BratuWorkspace(const BlockLayout& layout, Eigen::Index own) : halo(layout, own) {}
  petsc::Halo halo;
  Eigen::VectorXd u_ext;  // own points, then ghosts
};

class DistributedBratu final : public Problem {
 public:
  explicit DistributedBratu(const BratuOptions& options) : whole_(options) {
    const ProcessGroup group = petsc::world();
    const int rank = group.rank, ranks = group.size;
    const long n = whole_.rows(), s = whole_.side();
    if (n < ranks)
      throw std::invalid_argument("bratu: " + std::to_string(n) + " points cannot be spread over " +
                                  std::to_string(ranks) + " ranks");
    const petsc::Split own = petsc::even_split(n, rank, ranks);
    block_ = petsc::make_row_block(n, n, own.first, own.count, own.first, own.count,
                                   [s, n](long i, std::vector<long>& out) {
                                     out.clear();
                                     for (long j : {i - s, i - 1, i, i + 1, i + s})
                                       if (j >= 0 && j < n &&
                                           (j == i || j == i - s || j == i + s || j / s == i / s))
                                         out.push_back(j);
                                   });
    distribution_ = std::make_unique<petsc::MpiDistribution>(PETSC_COMM_WORLD, block_.layout);
  }

  std::string name() const override {
    return whole_.name() + " on " + std::to_string(distribution_->ranks()) + " ranks";
  }
  int rows() const override { return static_cast<int>(block_.pattern.rows()); }
  int cols() const override { return static_cast<int>(block_.own_cols); }
  JacobianStorage storage() const override { return JacobianStorage::Sparse; }
  Eigen::SparseMatrix<double> jacobian_pattern() const override { return block_.pattern; }
  const Distribution* distribution() const override { return distribution_.get(); }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override {
    auto ws = std::make_unique<BratuWorkspace>(block_.layout, block_.own_cols);
    ws->u_ext.setZero(block_.pattern.cols());
    return ws;
  }

  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    auto* ws = workspace_as<BratuWorkspace>(out.workspace.get());
    if (ws == nullptr) throw std::logic_error(name() + ": evaluation was not prepared for it");
    ws->halo.exchange(x, ws->u_ext);
    const double* u = ws->u_ext.data();
    const auto at = [&](long j) { return u[block_.local_column(j)]; };
    const BratuProblem::Manufactured m = whole_.manufactured(t);
    const long first = block_.layout.first_row;
    for (Eigen::Index l = 0; l < out.f.size(); ++l)
      whole_.row(first + l, m, at, out.f[l], request.time_derivative ? &out.f_t[l] : nullptr);
    if (!request.jacobian) return;
    Eigen::SparseMatrix<double>& J = out.J_f_x_sparse;  // local columns: own points first
    for (Eigen::Index c = 0; c < J.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(J, c); it; ++it)
        it.valueRef() = it.row() == c ? whole_.diagonal(m, u[c]) : whole_.coupling();
  }

  bool has_exact_solution() const override { return true; }
  Eigen::VectorXd exact_solution(double t) const override {
    const BratuProblem::Manufactured m = whole_.manufactured(t);
    Eigen::VectorXd x(block_.own_cols);
    for (Eigen::Index c = 0; c < x.size(); ++c) x[c] = whole_.exact_at(block_.layout.first_row + c, m);
    return x;
  }

 private:
  BratuProblem whole_;  // the formulas and sizes (two vectors of the grid's side)
  petsc::RowBlock block_;
  std::unique_ptr<petsc::MpiDistribution> distribution_;
};

}  // namespace

std::unique_ptr<Problem> make_distributed_bratu(const BratuOptions& options) {
  return std::make_unique<DistributedBratu>(options);
}

}  // namespace tvsolve
