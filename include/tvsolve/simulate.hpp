// Drives a stepper over the samples t_k = t0 + kΔ, k = 0, 1, … while t_k < tf.
#pragma once

#include "tvsolve/disturbance.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/stepper.hpp"

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

// How ω_k enters the bracket u_k of the update (docs/noise.md derives each from its model).
enum class NoiseInjection {
  ScaledBySamplingPeriod,  // u_k += Δ·ω_k (default; matches the magnitudes of seed 000 Table I)
  Raw,                     // u_k += ω_k
  Squared,                 // u_k += Δ²·ω_k
};
const char* to_string(NoiseInjection injection);
// Throws std::invalid_argument naming the known conventions.
NoiseInjection parse_noise_injection(const std::string& text);
// Every convention, in the order `scaled`, `raw`, `squared`.
const std::vector<NoiseInjection>& noise_injections();
// The factor ω_k is multiplied by before it enters the bracket: Δ, 1 or Δ². The one place
// where the convention acts on a run.
double injection_factor(NoiseInjection injection, double dt);

// The samples over which MSSRE is taken: t_begin ≤ t_k < t_end.
struct Window {
  double t_begin = 0.0;
  double t_end = 0.0;
};

// The state of a run between two samples: all that resume() needs to continue
// it as if it had never stopped (a checkpoint file holds one, checkpoint.hpp).
struct RunState {
  long next_sample = 0;  // the sample the run continues with
  StepperState stepper;  // after the update of sample next_sample − 1
  // The part of the problem's workspace that carries over between samples
  // (Problem::save_workspace: a warm start); empty for most problems.
  std::map<std::string, Eigen::VectorXd> problem_state;
  // The summary so far.
  long samples = 0;            // samples measured: next_sample
  long window_samples = 0;     // of them inside the MSSRE window
  double window_max = -1.0;    // the largest residual in the window so far; −1: none yet
  long solver_iterations = 0;
  int max_solver_iterations = 0;  // the most in one update so far
  double update_seconds = 0.0;  // Σ of the update times (ACTPU's numerator)
  double wall_seconds = 0.0;    // wall time of the run so far
  // The residual scale the divergence rule measures growth against (SimulateOptions::
  // divergence_growth), fixed at the first sample; −1: not yet.
  double residual_scale = -1.0;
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
  // And so does a residual above divergence_growth times the problem's own scale: the larger
  // of the first residual ‖f(x0, t0)‖ and the residual of x = 0, ‖f(0, t0)‖ (‖q‖ of P x = q;
  // for a tracking problem, how far its path starts from the zero pose). 0: no such rule.
  // The default separates the runs of the seed papers, under their largest noises (at most
  // 7·10¹ times their scale), from runs that leave the problem (docs/reliability.md).
  double divergence_growth = 1e4;
  bool keep_trace = true;  // keep every sample in Result::trace
  // When set and raised (by a signal handler, another thread), the run stops
  // before its next sample with RunStatus::Interrupted, keeping what it computed.
  const std::atomic<bool>* interrupt = nullptr;
  // When set, asked between samples at most every poll_seconds (by time, not by samples: one
  // sample takes from a microsecond to seconds), from the thread of the run; true stops the
  // run as `interrupt` does. For hosts whose interrupts arrive by asking (Python's
  // PyErr_CheckSignals). The driver reads a steady clock each sample only when it is set.
  std::function<bool()> poll;
  double poll_seconds = 0.05;
  // When set, the driver hands its progress to `checkpoint` before every
  // sample k > its first with k % checkpoint_every == 0 (0: never), and before
  // it stops for an interrupt. Only formulations whose state lives in the
  // stepper and the problem's workspace can do so (Formulation::resumable()).
  std::function<void(const RunState&)> checkpoint;
  long checkpoint_every = 0;
  bool IsValid(std::string* why) const;
  Window effective_window() const;
  // Number of samples: the k with t0 + kΔ < tf.
  long sample_count() const;
};

enum class RunStatus {
  Completed,
  Diverged,          // a residual above the threshold
  NonFinite,         // a residual or state that is not finite
  Singular,          // the backend could not factorize J
  EvaluationFailed,  // the problem could not be evaluated (Evaluation::fail)
  NotConverged,      // an iterative backend stopped before its tolerance
  Interrupted,       // SimulateOptions::interrupt was raised
  OutOfMemory,       // memory could not be had (a std::bad_alloc, a backend's status)
  Fold,              // the estimate of σ_min(J) reached the problem's fold tolerance (FoldWatch)
  JointLimit,        // the problem's bounds blocked the update (Problem::limit_step)
};
const char* to_string(RunStatus status);
// The exit status of a program whose run ended so: 0 completed, 3 diverged, 4 non-finite,
// 5 singular, 6 evaluation failed, 7 not converged, 8 out of memory, 9 fold, 10 joint limit,
// 130 interrupted (as by SIGINT).
int process_exit_code(RunStatus status);

struct Sample {
  long k;
  double t;
  double residual;     // ‖f(x_k, t_k)‖₂, noise-free
  int iterations = 0;  // of the linear solve of this sample's update (iterative backends)
};

// A summary that explains itself (Ceres' Summary::BriefReport). A field added
// here must reach RunState if it accumulates over samples (resume() promises
// the uninterrupted run's summary): tests/test_checkpoint.cpp binds every
// field by name (check_same_summary), so it stops compiling until it is compared.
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
  // Average seconds per update: the sample loop's time (updates, their
  // disturbance terms, the driver's bookkeeping) without the observers' and the
  // last sample's measurement, divided by the updates.
  double actpu = 0.0;
  double wall_seconds = 0.0;
  long solver_iterations = 0;  // Σ over the updates of the linear solver's iterations
  int max_solver_iterations = 0;  // the most in one update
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
  Eigen::VectorXd x_final;     // the state of the last sample whose residual was measured
};

// How a run turns its samples into stepper calls: the driver's policy. The
// position level hands the stepper f(x, t) itself; the velocity level of
// serial arms (problems/tracking, velocity_tracking.hpp) hands it the
// velocity equation of each sample and integrates the joints.
class Formulation {
 public:
  virtual ~Formulation() = default;
  // The problem whose state and residual the run reports (the observers see it).
  virtual const Problem& problem() const = 0;
  // For the summary: "paper-linear", "puma560-tricuspid (velocity level)".
  virtual std::string describe() const = 0;
  // Rows of the equation the stepper solves: the size of the disturbance term.
  virtual int equation_rows() const = 0;
  // Resets the stepper for a run from the state x0 (throws std::invalid_argument
  // on a bad x0). The formulation makes the run's workspace of the equation the
  // stepper solves and hands it to the stepper (Stepper::reset): per-sample
  // parameters reach the problem through it, not through the stepper. The
  // stepper is bound to a problem the formulation holds: the formulation
  // outlives the run.
  virtual void start(Stepper& stepper, const Eigen::VectorXd& x0) = 0;
  // Measures sample k — its residual into the report's residual_norm and the
  // run's state x_k into state() — and, unless `last`, makes its update with
  // the disturbance term d_k.
  virtual StepReport advance(Stepper& stepper, long k, double t, double dt,
                             const Eigen::Ref<const Eigen::VectorXd>& d_k, bool last) = 0;
  // x_k of the sample last measured.
  virtual const Eigen::VectorXd& state() const = 0;
  // True when the stepper and workspace() hold the whole state of a run, so
  // that RunState can continue it (checkpoints, resume()).
  virtual bool resumable() const { return false; }
  // The run's workspace of problem(), made by start() and shared with the
  // stepper, which a checkpoint saves and resume() restores; nullptr when the
  // problem needs none (or before start()). Asked of resumable formulations only.
  virtual ProblemWorkspace* workspace() { return nullptr; }
};

// The stepper solves f(x, t) = 0 of the problem itself.
class PositionLevel final : public Formulation {
 public:
  explicit PositionLevel(const Problem& problem) : problem_(problem) {}
  const Problem& problem() const override { return problem_; }
  std::string describe() const override { return problem_.name(); }
  int equation_rows() const override { return problem_.rows(); }
  void start(Stepper& stepper, const Eigen::VectorXd& x0) override;
  StepReport advance(Stepper& stepper, long k, double t, double dt,
                     const Eigen::Ref<const Eigen::VectorXd>& d_k, bool last) override;
  const Eigen::VectorXd& state() const override { return x_k_; }
  bool resumable() const override { return true; }
  ProblemWorkspace* workspace() override { return workspace_.get(); }

 private:
  const Problem& problem_;
  std::shared_ptr<ProblemWorkspace> workspace_;  // the run's, shared with the stepper
  Eigen::VectorXd x_k_;
};

// The one driver loop. Throws std::invalid_argument on invalid options or an
// x0 of the wrong size; a run that stops early (diverged, non-finite,
// singular, …) returns normally with that status and keeps what it computed.
Result simulate(Formulation& formulation, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers = {});
// At position level.
Result simulate(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers = {});

// Continues a position-level run from `progress` (a checkpoint): the stepper
// is reset for `problem`, restored, and run from sample progress.next_sample
// on; the observers see on_start and those samples only (so does
// Result::trace). With the problem, stepper, disturbance and options of the
// first run, every sample and the summary equal that run's, bit for bit
// (timings apart; the message adds " (resumed at k = N)"). Throws std::invalid_argument on progress that does not fit.
Result resume(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
              const SimulateOptions& options, const RunState& progress,
              const std::vector<Observer*>& observers = {});

// The checks resume() makes of `progress` against the run's options alone (the sample
// where it continues inside the run, its counts consistent): std::invalid_argument
// "resume: the saved progress …". `tvsolve run --resume` checks a checkpoint so when it
// reads it, before what depends on its counts (the size of the trace still to write).
void check_progress(const SimulateOptions& options, const RunState& progress);

// MSSRE of a trace over a window (NaN when no sample falls inside).
double mssre(const std::vector<Sample>& trace, const Window& window);

}  // namespace tvsolve
