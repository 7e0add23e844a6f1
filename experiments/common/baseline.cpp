#include "tvsolve/experiments/baseline.hpp"

#include <limits>

namespace tvsolve::experiments {

std::vector<Method> seed000_methods() {
  std::vector<Method> methods = {{"MNI", "mni"}, {"ZNN", "znn"}, {"NRI", "nri"}};
#ifdef TVSOLVE_HAVE_CERES
  methods.push_back({kBaselineLabel, "ceres"});
#endif
  return methods;
}

bool has_method(const std::vector<Method>& methods, const std::string& label) {
  for (const Method& m : methods)
    if (m.label == label) return true;
  return false;
}

SolvedResidualMeter::SolvedResidualMeter(const Problem& problem) : problem_(problem) {
  prepare_evaluation(problem_, eval_);
}

void SolvedResidualMeter::on_sample(const Sample& sample, const Eigen::VectorXd& x_k) {
  if (started_) {  // x_k is what the update made at t_{k−1}
    eval_.failed = false;
    problem_.evaluate(x_k, previous_.t, EvalRequest{}, eval_);
    const double r = eval_.failed ? std::numeric_limits<double>::quiet_NaN() : eval_.f.norm();
    trace_.push_back(Sample{previous_.k, previous_.t, r});
  }
  started_ = true;
  previous_ = sample;
}

double iterations_per_update(const Summary& summary) {
  if (summary.steps == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(summary.solver_iterations) / static_cast<double>(summary.steps);
}

}  // namespace tvsolve::experiments
