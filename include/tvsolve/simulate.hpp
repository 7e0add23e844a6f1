// Drives a stepper over the samples t_k = t0 + kΔ, k = 0, 1, … while t_k < tf.
#pragma once

#include "tvsolve/disturbance.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/stepper.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace tvsolve {

// How ω_k enters the bracket u_k of the update (docs/noise.md).
enum class NoiseInjection {
  ScaledBySamplingPeriod,  // u_k += Δ·ω_k (default; matches the magnitudes of seed 000 Table I)
  Raw,                     // u_k += ω_k
};
const char* to_string(NoiseInjection injection);
NoiseInjection parse_noise_injection(const std::string& text);

// The samples over which MSSRE is taken: t_begin ≤ t_k < t_end.
struct Window {
  double t_begin = 0.0;
  double t_end = 0.0;
};

struct SimulateOptions {
  double t0 = 0.0;
  double tf = 10.0;
  double dt = 0.01;  // Δ, the sampling period
  NoiseInjection injection = NoiseInjection::ScaledBySamplingPeriod;
  // MSSRE window; when unset, the second half of [t0, tf).
  bool window_set = false;
  Window window;
  // A residual above this (or non-finite) stops the run as diverged.
  double divergence_threshold = 1e10;
  bool keep_trace = true;  // keep every sample in Result::trace
  bool IsValid(std::string* why) const;
  Window effective_window() const;
  // Number of samples: the k with t0 + kΔ < tf.
  long sample_count() const;
};

enum class RunStatus { Completed, Diverged, NonFinite, Singular };
const char* to_string(RunStatus status);

struct Sample {
  long k;
  double t;
  double residual;  // ‖f(x_k, t_k)‖₂, noise-free
};

// A summary that explains itself (Ceres' Summary::BriefReport).
struct Summary {
  RunStatus status = RunStatus::Completed;
  std::string message = "not run";
  std::string problem, stepper, backend, disturbance;
  double dt = 0.0;
  long samples = 0;        // samples whose residual was measured
  long steps = 0;          // updates made
  Window window;
  long window_samples = 0; // samples inside the window (0: MSSRE undefined, NaN)
  double mssre = 0.0;      // max ‖e_k‖₂ over the window
  double actpu = 0.0;      // average seconds per update (the stepper's step only)
  double wall_seconds = 0.0;
  std::string brief_report() const;
};

// Receives the run as it goes (CSV writer, progress, plots).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Problem& /*problem*/, const SimulateOptions& /*options*/) {}
  virtual void on_sample(const Sample& /*sample*/, const Eigen::VectorXd& /*x_k*/) {}
  virtual void on_finish(const Summary& /*summary*/) {}
};

struct Result {
  Summary summary;
  std::vector<Sample> trace;   // when keep_trace
  Eigen::VectorXd x_final;     // the last iterate whose residual was measured
};

// Throws std::invalid_argument on invalid options or x0 of the wrong size.
Result simulate(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers = {});

// The bookkeeping every driver of a run shares (simulate(), and drivers such as
// simulate_velocity_level that step a stepper their own way): the trace, the
// observers, the window's maximum, the stop conditions and the closing summary.
// Fill the names in result.summary, then record each sample, check each update,
// and finish once.
class RunRecorder {
 public:
  using Clock = std::chrono::steady_clock;
  RunRecorder(Result& result, const Problem& problem, const SimulateOptions& options,
              const std::vector<Observer*>& observers);
  // Records sample k with its measured residual and state; false when the run
  // must stop there (non-finite residual or state, or divergence).
  bool record(long k, double t, double residual, const Eigen::VectorXd& state);
  // False when the update made at sample k failed (its status is then set).
  bool check_update(long k, double t, const StepInfo& info, const PseudoInverse& backend);
  void add_update_time(double seconds) { update_seconds_ += seconds; }
  // Closes the summary (MSSRE, ACTPU over `steps` updates, wall time, message) and tells the observers.
  void finish(long steps);

 private:
  Result& result_;
  const SimulateOptions& options_;
  const std::vector<Observer*>& observers_;
  Clock::time_point wall_start_;
  double update_seconds_ = 0.0;
  double worst_ = -1.0;
  std::string stop_;
};

// MSSRE of a trace over a window (NaN when no sample falls inside).
double mssre(const std::vector<Sample>& trace, const Window& window);

}  // namespace tvsolve
