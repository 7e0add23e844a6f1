// The Ceres model of one sample's least-squares problem min ‖f(x, t_k) + d_k‖²,
// built once per run and aimed at each sample. Private to solvers/ceres/.
//
// The tvsolve Problem evaluates f and J all at once, while Ceres asks each
// residual block separately; an EvaluationCallback bridges the two: before
// Ceres reads any residual block at a point, PrepareForEvaluation evaluates
// the problem there once, and the cost functions copy their part of it.
#pragma once

#include "tvsolve/problem.hpp"

#include <ceres/ceres.h>

#include <memory>
#include <string>

namespace tvsolve::ceres_detail {

class SampleEvaluation final : public ceres::EvaluationCallback {
 public:
  // `x` is the memory Ceres' parameter blocks point into; it and `problem`
  // must outlive this. Evaluates with the run's `workspace` (Stepper::reset).
  SampleEvaluation(const Problem& problem, Eigen::VectorXd& x,
                   std::shared_ptr<ProblemWorkspace> workspace);

  // The equation of the next evaluations and solve: f(·, t) + d.
  void aim(double t);
  void set_disturbance(const Eigen::Ref<const Eigen::VectorXd>& d) { d_ = d; }
  // Evaluates at the current x (reused by Ceres' first request when it is at that point).
  void evaluate_now(bool jacobian) { evaluate(jacobian); }
  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

  const Problem& problem() const { return problem_; }
  const Evaluation& evaluation() const { return eval_; }
  Evaluation& evaluation() { return eval_; }
  const Eigen::VectorXd& disturbance() const { return d_; }
  // The last evaluation can be handed to Ceres: it did not fail, its numbers
  // are finite, and a sparse J kept the announced pattern.
  bool usable() const { return usable_; }
  // Why not, in one line (empty when usable).
  const std::string& trouble() const { return trouble_; }

 private:
  void evaluate(bool jacobian);

  const Problem& problem_;
  Eigen::VectorXd& x_;
  Evaluation eval_;
  Eigen::SparseMatrix<double> pattern_;  // sparse problems: the announced pattern
  double t_ = 0.0;
  Eigen::VectorXd d_;
  Eigen::VectorXd at_;  // the point of the last evaluation
  bool has_values_ = false, has_jacobian_ = false, usable_ = false;
  std::string trouble_;
};

// Adds the residual blocks of the problem to `model`, on parameter blocks in
// `x`: one block of all m rows on x for a dense problem, one block per row
// with its pattern's entries of x as scalar parameter blocks for a sparse one.
void add_residual_blocks(SampleEvaluation& sample, Eigen::VectorXd& x, ceres::Problem& model);

}  // namespace tvsolve::ceres_detail
