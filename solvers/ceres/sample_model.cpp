#include "sample_model.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace tvsolve::ceres_detail {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

bool same_pattern(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

// All m residuals on one parameter block of the n unknowns.
class DenseResiduals final : public ceres::CostFunction {
 public:
  explicit DenseResiduals(const SampleEvaluation& sample) : sample_(sample) {
    set_num_residuals(sample.problem().rows());
    mutable_parameter_block_sizes()->push_back(sample.problem().cols());
  }

  bool Evaluate(double const* const* /*parameters: the sample evaluated them*/, double* residuals,
                double** jacobians) const override {
    if (!sample_.usable()) return false;  // Ceres rejects the point (at x_k: the solve fails)
    const Evaluation& e = sample_.evaluation();
    const Eigen::Index m = e.f.size();
    Eigen::Map<Eigen::VectorXd>(residuals, m) = e.f + sample_.disturbance();
    if (jacobians != nullptr && jacobians[0] != nullptr)
      Eigen::Map<RowMajorMatrix>(jacobians[0], m, e.J_f_x.cols()) = e.J_f_x;
    return true;
  }

 private:
  const SampleEvaluation& sample_;
};

// Row `row` of a sparse problem, on the unknowns of its pattern (one scalar
// parameter block each); value_index[b] is the entry of J's value array that
// is ∂f_row/∂(block b).
class SparseRow final : public ceres::CostFunction {
 public:
  SparseRow(const SampleEvaluation& sample, Eigen::Index row, std::vector<Eigen::Index> value_index)
      : sample_(sample), row_(row), value_index_(std::move(value_index)) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(value_index_.size(), 1);
  }

  bool Evaluate(double const* const* /*parameters*/, double* residuals,
                double** jacobians) const override {
    if (!sample_.usable()) return false;
    const Evaluation& e = sample_.evaluation();
    residuals[0] = e.f[row_] + sample_.disturbance()[row_];
    if (jacobians != nullptr) {
      const double* values = e.J_f_x_sparse.valuePtr();
      for (std::size_t b = 0; b < value_index_.size(); ++b)
        if (jacobians[b] != nullptr) jacobians[b][0] = values[value_index_[b]];
    }
    return true;
  }

 private:
  const SampleEvaluation& sample_;
  Eigen::Index row_;
  std::vector<Eigen::Index> value_index_;
};

}  // namespace

SampleEvaluation::SampleEvaluation(const Problem& problem, Eigen::VectorXd& x,
                                   std::shared_ptr<ProblemWorkspace> workspace)
    : problem_(problem), x_(x) {
  prepare_evaluation(problem_, eval_, std::move(workspace));
  if (problem_.storage() == JacobianStorage::Sparse) {
    eval_.J_f_x_sparse.makeCompressed();
    pattern_ = eval_.J_f_x_sparse;
  }
  d_.setZero(problem_.rows());
  at_.setZero(problem_.cols());
}

void SampleEvaluation::aim(double t) {
  t_ = t;
  has_values_ = has_jacobian_ = false;
}

void SampleEvaluation::PrepareForEvaluation(bool evaluate_jacobians,
                                            bool /*new_evaluation_point*/) {
  // Compared with the point itself rather than trusted to the flag, so that
  // the measurement at x_k also serves Ceres' first evaluation.
  evaluate(evaluate_jacobians);
}

void SampleEvaluation::evaluate(bool jacobian) {
  if (has_values_ && (has_jacobian_ || !jacobian) && (x_.array() == at_.array()).all()) return;
  EvalRequest request;
  request.jacobian = jacobian;
  eval_.failed = false;
  problem_.evaluate(x_, t_, request, eval_);
  at_ = x_;
  has_values_ = true;
  has_jacobian_ = jacobian;
  usable_ = false;
  trouble_.clear();
  const bool sparse = problem_.storage() == JacobianStorage::Sparse;
  if (eval_.failed) {
    trouble_ = problem_.name() + ": " + eval_.failure;
  } else if (!eval_.f.allFinite()) {
    trouble_ = "f(x, t) is not finite";
  } else if (jacobian && sparse) {
    eval_.J_f_x_sparse.makeCompressed();
    if (!same_pattern(eval_.J_f_x_sparse, pattern_))
      trouble_ = problem_.name() + ": the sparse Jacobian's pattern differs from the one announced";
    else if (!Eigen::Map<const Eigen::VectorXd>(eval_.J_f_x_sparse.valuePtr(),
                                                 eval_.J_f_x_sparse.nonZeros()).allFinite())
      trouble_ = "J(x, t) is not finite";
  } else if (jacobian && !eval_.J_f_x.allFinite()) {
    trouble_ = "J(x, t) is not finite";
  }
  usable_ = trouble_.empty();
}

void add_residual_blocks(SampleEvaluation& sample, Eigen::VectorXd& x, ceres::Problem& model) {
  const Problem& problem = sample.problem();
  if (problem.storage() == JacobianStorage::Dense) {
    model.AddResidualBlock(new DenseResiduals(sample), nullptr, x.data());
    return;
  }
  // Rows of the column-major pattern: for each row, its columns and the
  // positions of their entries in the value array.
  const Eigen::SparseMatrix<double>& J = sample.evaluation().J_f_x_sparse;
  std::vector<std::vector<Eigen::Index>> columns(static_cast<std::size_t>(J.rows())),
      entries(static_cast<std::size_t>(J.rows()));
  for (Eigen::Index j = 0; j < J.outerSize(); ++j)
    for (Eigen::Index p = J.outerIndexPtr()[j]; p < J.outerIndexPtr()[j + 1]; ++p) {
      const auto row = static_cast<std::size_t>(J.innerIndexPtr()[p]);
      columns[row].push_back(j);
      entries[row].push_back(p);
    }
  std::vector<double*> blocks;
  for (std::size_t row = 0; row < columns.size(); ++row) {
    if (columns[row].empty()) continue;  // a row no unknown moves: constant in the cost
    blocks.clear();
    for (Eigen::Index j : columns[row]) blocks.push_back(x.data() + j);
    model.AddResidualBlock(new SparseRow(sample, static_cast<Eigen::Index>(row), entries[row]),
                           nullptr, blocks);
  }
}

}  // namespace tvsolve::ceres_detail
