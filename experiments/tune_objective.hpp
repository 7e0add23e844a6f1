// The objective the tuner minimizes: the runs of one point of gains, one per
// scenario, each scored (MSSRE or settling time, plus the weighted control
// effort), and the worst score taken. The objective is the maximum of its
// terms — every window sample's ‖e_k‖ (+ the weighted effort) of every
// scenario for MSSRE, one score per scenario for the settling time — which
// the tuner hands to COBYLA as constraints of the epigraph form (tune.cpp).
// Private to experiments/tune*.cpp.
#pragma once

#include "tvsolve/experiments/tune.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tvsolve::tune_detail {

class RunMeasures;

class Scorer {
 public:
  // Builds the problem once and every scenario's disturbance, checking the
  // base run whole (make_run) with the tuned gains at `start`, a point of the
  // region: throws std::invalid_argument on bad input.
  Scorer(const Plugins& plugins, const TuneOptions& options, std::vector<std::string> names,
         const std::vector<double>& start);
  ~Scorer();

  // Runs every scenario with the tuned gains set to `gains` (names order);
  // `terms` gets the terms (always term_count() of them).
  TuneEvaluation evaluate(const std::vector<double>& gains, std::vector<double>& terms);
  std::size_t term_count() const;

  long runs() const { return runs_; }
  // "MSSRE over t in [1, 4) + 0.1 * control effort, worst case over 4 scenarios".
  std::string describe() const;

 private:
  struct Scenario;
  Config gains_at(const std::vector<double>& gains) const;
  double settling_score(const RunMeasures& measures) const;

  const Plugins& plugins_;
  const TuneOptions& options_;
  std::vector<std::string> names_;
  BackendMaker backend_;
  std::unique_ptr<Problem> problem_;
  Eigen::VectorXd x0_;
  std::vector<Scenario> scenarios_;
  long window_samples_ = 0;  // samples in the MSSRE window
  long runs_ = 0;
};

}  // namespace tvsolve::tune_detail
