#include "tvsolve/problem.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace tvsolve {

Eigen::SparseMatrix<double> Problem::jacobian_pattern() const {
  throw std::logic_error("problem '" + name() + "' has a dense Jacobian: it announces no pattern");
}

void Problem::save_workspace(const ProblemWorkspace&,
                             std::map<std::string, Eigen::VectorXd>&) const {}

void Problem::restore_workspace(ProblemWorkspace&,
                                const std::map<std::string, Eigen::VectorXd>& parts) const {
  if (!parts.empty())
    throw std::invalid_argument("problem '" + name() + "' keeps no state between samples, but '" +
                                parts.begin()->first + "' was saved for it");
}

Eigen::VectorXd Problem::default_initial_state() const { return Eigen::VectorXd::Zero(cols()); }

bool Problem::limit_step(const Eigen::Ref<const Eigen::VectorXd>&, double, const Evaluation&,
                         Eigen::Ref<Eigen::VectorXd>, std::string&) const {
  return true;  // no bounds: every update is feasible
}

Eigen::VectorXd Problem::exact_solution(double /*t*/) const {
  throw std::logic_error("problem '" + name() + "' does not know its exact solution");
}

double Problem::norm(const Eigen::Ref<const Eigen::VectorXd>& f) const {
  const Distribution* d = distribution();
  return d ? std::sqrt(d->sum(f.squaredNorm())) : f.norm();
}

Eigen::Index global_rows(const Problem& problem) {
  const Distribution* d = problem.distribution();
  return d ? d->global_rows() : problem.rows();
}

Eigen::Index global_cols(const Problem& problem) {
  const Distribution* d = problem.distribution();
  return d ? d->global_cols() : problem.cols();
}

bool on_all_ranks(const Problem& problem, bool local) {
  const Distribution* d = problem.distribution();
  return d ? d->all(local) : local;
}

void prepare_evaluation(const Problem& problem, Evaluation& eval) {
  prepare_evaluation(problem, eval, problem.make_workspace());
}

void prepare_evaluation(const Problem& problem, Evaluation& eval,
                        std::shared_ptr<ProblemWorkspace> workspace) {
  const int m = problem.rows(), n = problem.cols();
  // A rank's Jacobian has its own columns, then the ghosts its rows read.
  const Distribution* d = problem.distribution();
  const Eigen::Index pattern_cols =
      n + (d ? static_cast<Eigen::Index>(d->layout().ghost_cols.size()) : 0);
  eval.f.setZero(m);
  eval.f_t.setZero(m);
  if (problem.storage() == JacobianStorage::Dense) {
    eval.J_f_x.setZero(m, n);
    eval.J_f_x_sparse.resize(0, 0);
  } else {
    eval.J_f_x.resize(0, 0);
    eval.J_f_x_sparse = problem.jacobian_pattern();
    eval.J_f_x_sparse.makeCompressed();
    if (eval.J_f_x_sparse.rows() != m || eval.J_f_x_sparse.cols() != pattern_cols)
      throw std::logic_error("problem '" + problem.name() + "' announces a " +
                             std::to_string(eval.J_f_x_sparse.rows()) + " x " +
                             std::to_string(eval.J_f_x_sparse.cols()) + " pattern for a " +
                             std::to_string(m) + " x " + std::to_string(pattern_cols) +
                             " Jacobian");
  }
  eval.workspace = std::move(workspace);
}

}  // namespace tvsolve
