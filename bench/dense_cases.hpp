// The cases of bench_dense that bench/instruction_counts.cpp counts too, set up once here so
// that both programs time and count the same work: one MNI update of the m × (m + 1) paper
// system, one MNI sample of the PUMA 560 on its tricuspid, and the 500-sample PUMA run through
// simulate() and through a bare loop of step() calls. Each case is built (problem, stepper,
// reset) by its constructor; its iteration is one call.
#pragma once

#include "tvsolve/builtin.hpp"
#include "tvsolve/disturbance.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/simulate.hpp"

#include <algorithm>
#include <memory>
#include <string>

namespace tvsolve::bench {

constexpr double kTheta = 0.25;    // MNI's gain, the default
constexpr double kNoise = 1e-3;    // the disturbance term d_k of every update
constexpr double kPaperDt = 1e-3;  // the 10 × 11 updates sweep t over [0, 1)
constexpr double kPumaDt = 0.01;   // seed 000's PUMA task: Δ = 0.01, T = 5 s
constexpr long kPumaSamples = 500;

inline double paper_time(long k) { return kPaperDt * static_cast<double>(k % 1000); }
inline double puma_time(long k) { return kPumaDt * static_cast<double>(k % kPumaSamples); }

// MNI updates of the m × (m + 1) paper system, t sweeping [0, 1) and round again.
class PaperUpdates {
 public:
  PaperUpdates(const std::string& backend, int m)
      : problem_(m, m + 1),
        stepper_(builtin_plugins().stepper("mni", Config(), backend)),
        d_(Eigen::VectorXd::Constant(m, kNoise)) {
    stepper_->reset(problem_, Eigen::VectorXd::Zero(m + 1));
  }
  void step() { stepper_->step(paper_time(k_++), kPaperDt, d_); }
  const Eigen::VectorXd& x() const { return stepper_->x(); }

 private:
  PaperLinearSystem problem_;
  std::unique_ptr<Stepper> stepper_;
  Eigen::VectorXd d_;
  long k_ = 0;
};

// The PUMA 560 tracking its tricuspid at position level (seed 000 Sec. V).
struct PumaTask {
  PumaTask()
      : owner(builtin_plugins().problem("puma560-tricuspid")),
        problem(dynamic_cast<const PositionTrackingProblem&>(*owner)),
        q0(problem.default_initial_state()) {}
  std::unique_ptr<Problem> owner;
  const PositionTrackingProblem& problem;
  Eigen::VectorXd q0;
};

// MNI samples of the PUMA task, t going round its 500 samples.
class PumaSamples {
 public:
  explicit PumaSamples(const std::string& backend)
      : stepper_(builtin_plugins().stepper("mni", Config(), backend)),
        d_(Eigen::VectorXd::Constant(3, kNoise)) {
    stepper_->reset(task_.problem, task_.q0);
  }
  void step() { stepper_->step(puma_time(k_++), kPumaDt, d_); }
  const Eigen::VectorXd& x() const { return stepper_->x(); }

 private:
  PumaTask task_;
  std::unique_ptr<Stepper> stepper_;
  Eigen::VectorXd d_;
  long k_ = 0;
};

// The whole 500-sample PUMA run through simulate() (no trace kept); run() returns its MSSRE.
class PumaSimulateRuns {
 public:
  explicit PumaSimulateRuns(const std::string& backend)
      : stepper_(builtin_plugins().stepper("mni", Config(), backend)),
        zero_(make_zero_disturbance()) {
    options_.dt = kPumaDt;
    options_.tf = kPumaDt * kPumaSamples;
    options_.keep_trace = false;
  }
  double run() { return simulate(task_.problem, *stepper_, *zero_, task_.q0, options_).summary.mssre; }

 private:
  PumaTask task_;
  std::unique_ptr<Stepper> stepper_;
  std::unique_ptr<Disturbance> zero_;
  SimulateOptions options_;
};

// The same reset and step() calls as PumaSimulateRuns in a bare loop: the difference is the
// driver's work. run() returns the largest residual norm.
class PumaStepLoops {
 public:
  explicit PumaStepLoops(const std::string& backend)
      : stepper_(builtin_plugins().stepper("mni", Config(), backend)),
        zero_(Eigen::VectorXd::Zero(3)) {}
  double run() {
    stepper_->reset(task_.problem, task_.q0);
    double worst = 0.0;
    for (long k = 0; k + 1 < kPumaSamples; ++k)
      worst = std::max(worst, stepper_->step(puma_time(k), kPumaDt, zero_).residual_norm);
    return std::max(worst, stepper_->residual_norm(puma_time(kPumaSamples - 1)));
  }

 private:
  PumaTask task_;
  std::unique_ptr<Stepper> stepper_;
  Eigen::VectorXd zero_;
};

}  // namespace tvsolve::bench
