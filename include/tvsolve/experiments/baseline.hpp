// The solve-to-convergence baseline beside the paper's rules (issue 9,
// docs/ceres.md): a row labelled "Ceres", the `ceres` stepper, that the Table I
// and PUMA 560 reproductions run like every other method, and the measures
// their assessments compare it on — how well each update solved its own
// sample's equation, and how many solver iterations it took.
#pragma once

#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/method.hpp"

#include "tvsolve/problem.hpp"
#include "tvsolve/simulate.hpp"

#include <string>
#include <utility>
#include <vector>

namespace tvsolve::experiments {

// The label the assessments find the baseline's row by.
inline const char* const kBaselineLabel = "Ceres";

// Seed 000's rules MNI, ZNN and NRI, then the Ceres row where the `ceres`
// stepper is built in (TVSOLVE_HAVE_CERES): the rows of Table I and PUMA 560.
std::vector<Method> seed000_methods();
// Whether a method is labelled `label`.
bool has_method(const std::vector<Method>& methods, const std::string& label);

// After each update k → k+1, ‖f(x_{k+1}, t_k)‖: the residual of the equation
// that update was made for, at the point it returned. Noise-free: under noise
// the update saw f + d_k, so it measures "the own equation" only without noise.
// NaN where the problem cannot evaluate at x_{k+1}.
class SolvedResidualMeter final : public Observer {
 public:
  explicit SolvedResidualMeter(const Problem& problem);
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  // One entry per update, at t = t_k (so mssre(trace, window) is its maximum over a window).
  std::vector<Sample> take() { return std::move(trace_); }

 private:
  const Problem& problem_;
  Evaluation eval_;
  bool started_ = false;
  Sample previous_{0, 0.0, 0.0};
  std::vector<Sample> trace_;
};

// A claim of docs/ceres.md about the baseline (Claim::source kBaselineSource).
Claim baseline_claim(const std::string& key, const std::string& said);
// Confirmed when `holding` of `of` cases hold, partly when some do.
Verdict verdict_of_count(std::size_t holding, std::size_t of);
// "Time per sample: it costs several times a rule's update": the baseline's
// `measure` (text, e.g. "median ACTPU over its cells") against the same
// measure of each rule, by label (NRI among them), confirmed above
// `factor` × the slowest rule's. Machine-dependent: the golden tests pin its
// numbers' sense, not its verdict.
Claim baseline_time_claim(const std::string& measure, double baseline,
                          const std::vector<std::pair<std::string, double>>& rules, double factor);

// Solver iterations per update (Summary::solver_iterations over the updates):
// Ceres' iterations for the baseline; 0 for a rule with a direct backend, whose
// update is one step.
double iterations_per_update(const Summary& summary);

}  // namespace tvsolve::experiments
