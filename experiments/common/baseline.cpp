#include "tvsolve/experiments/baseline.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/files.hpp"

#include <limits>
#include <sstream>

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

Claim baseline_claim(const std::string& key, const std::string& said) {
  Claim c;
  c.key = key;
  c.paper = said;
  c.source = kBaselineSource;
  return c;
}

Verdict verdict_of_count(std::size_t holding, std::size_t of) {
  return holding == of ? Verdict::Confirmed : holding > 0 ? Verdict::Partly : Verdict::NotConfirmed;
}

Claim baseline_time_claim(const std::string& measure, double baseline,
                          const std::vector<std::pair<std::string, double>>& rules,
                          double factor) {
  Claim c = baseline_claim("ceres-time", "Time per sample: it costs several times a rule's update");
  double slowest = 0.0, nri = std::numeric_limits<double>::quiet_NaN();
  std::string slowest_rule;
  for (const auto& [rule, seconds] : rules) {
    if (seconds > slowest) slowest = seconds, slowest_rule = rule;
    if (rule == "NRI") nri = seconds;
  }
  TextStream ours;
  ours << measure << " " << report::sci(baseline, 2) << " s: " << significant(baseline / nri, 2)
       << " times NRI's, " << significant(baseline / slowest, 2) << " times the slowest rule's ("
       << slowest_rule << ")";
  c.ours = ours.str();
  c.numbers = {{"over_nri", baseline / nri}, {"over_slowest", baseline / slowest}};
  c.verdict = baseline > factor * slowest ? Verdict::Confirmed : Verdict::NotConfirmed;
  c.why = "a machine-dependent claim; bench/bench_autodiff measures the step against a baseline";
  return c;
}

double iterations_per_update(const Summary& summary) {
  if (summary.steps == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(summary.solver_iterations) / static_cast<double>(summary.steps);
}

}  // namespace tvsolve::experiments
