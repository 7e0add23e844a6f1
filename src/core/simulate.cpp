#include "tvsolve/simulate.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/printable.hpp"
#include "tvsolve/work_budget.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve {

const char* to_string(NoiseInjection injection) {
  switch (injection) {
    case NoiseInjection::ScaledBySamplingPeriod: return "scaled";
    case NoiseInjection::Raw: return "raw";
    case NoiseInjection::Squared: return "squared";
  }
  return "?";
}

const std::vector<NoiseInjection>& noise_injections() {
  static const std::vector<NoiseInjection> all = {
      NoiseInjection::ScaledBySamplingPeriod, NoiseInjection::Raw, NoiseInjection::Squared};
  return all;
}

NoiseInjection parse_noise_injection(const std::string& text) {
  std::string known;
  for (NoiseInjection injection : noise_injections()) {
    if (text == to_string(injection)) return injection;
    known += (known.empty() ? "" : ", ") + std::string(to_string(injection));
  }
  throw std::invalid_argument("noise injection '" + text + "' is unknown (known: " + known + ")");
}

double injection_factor(NoiseInjection injection, double dt) {
  switch (injection) {
    case NoiseInjection::ScaledBySamplingPeriod: return dt;
    case NoiseInjection::Raw: return 1.0;
    case NoiseInjection::Squared: return dt * dt;
  }
  throw std::logic_error("injection_factor: unknown convention");
}

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::NonFinite: return "non-finite";
    case RunStatus::Singular: return "singular";
    case RunStatus::EvaluationFailed: return "evaluation-failed";
    case RunStatus::NotConverged: return "not-converged";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::OutOfMemory: return "out-of-memory";
    case RunStatus::Fold: return "fold";
    case RunStatus::JointLimit: return "joint-limit";
  }
  return "?";
}

int process_exit_code(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return 0;
    case RunStatus::Diverged: return 3;
    case RunStatus::NonFinite: return 4;
    case RunStatus::Singular: return 5;
    case RunStatus::EvaluationFailed: return 6;
    case RunStatus::NotConverged: return 7;
    case RunStatus::Interrupted: return 130;
    case RunStatus::OutOfMemory: return 8;
    case RunStatus::Fold: return 9;
    case RunStatus::JointLimit: return 10;
  }
  return 1;
}

bool SimulateOptions::IsValid(std::string* why) const {
  TextStream text;
  const auto n = [](double v) { return format_number(v); };
  auto fail = [why, &text]() {
    if (why) *why = text.str();
    return false;
  };
  if (!(std::isfinite(dt) && dt > 0)) return text << "dt = " << n(dt) << " must be > 0", fail();
  if (!std::isfinite(t0) || !std::isfinite(tf))
    return text << "t0 = " << n(t0) << " and tf = " << n(tf) << " must be finite", fail();
  if (!(tf > t0)) return text << "tf = " << n(tf) << " must be greater than t0 = " << n(t0), fail();
  if (t0 + dt == t0 || tf - dt == tf)
    return text << "dt = " << n(dt) << " is below the spacing of doubles at t0 = " << n(t0)
                << " or tf = " << n(tf) << ": time would not advance", fail();
  if ((tf - t0) / dt > 1e9)
    return text << "(tf - t0) / dt = " << n((tf - t0) / dt) << " samples exceeds the limit of 1e9", fail();
  if (window_set) {
    if (!std::isfinite(window.t_begin) || !std::isfinite(window.t_end) ||
        !(window.t_end > window.t_begin))
      return text << "window [" << n(window.t_begin) << ", " << n(window.t_end) << ") is empty", fail();
  }
  // The window must hold a sample, or MSSRE would be undefined.
  const Window w = effective_window();
  const long count = sample_count();
  const double first = std::max(0.0, std::ceil((w.t_begin - t0) / dt));
  bool holds = false;
  for (double k = std::max(0.0, first - 1); k <= first + 1 && k < static_cast<double>(count); ++k) {
    const double t = t0 + k * dt;
    holds = holds || (t >= w.t_begin && t < w.t_end);
  }
  if (!holds)
    return text << "window [" << n(w.t_begin) << ", " << n(w.t_end) << ") holds no sample of t in ["
                << n(t0) << ", " << n(tf) << ") with dt = " << n(dt), fail();
  if (!(divergence_threshold > 0))
    return text << "divergence_threshold = " << n(divergence_threshold) << " must be > 0", fail();
  if (!(divergence_growth == 0 || (divergence_growth >= 1 && std::isfinite(divergence_growth))))
    return text << "divergence_growth = " << n(divergence_growth)
                << " must be 0 (no growth rule) or a finite factor >= 1", fail();
  if (!(poll_seconds >= 0 && poll_seconds <= 3600))
    return text << "poll_seconds = " << n(poll_seconds) << " must be in [0, 3600]", fail();
  if (checkpoint_every < 0)
    return text << "checkpoint_every = " << checkpoint_every << " must be >= 0", fail();
  if (keep_trace) {  // the trace in memory: refused with its size rather than a bad_alloc
    WorkEstimate trace;
    trace.samples_per_run = static_cast<double>(count);
    trace.memory_bytes = static_cast<double>(count) * sizeof(Sample);
    try {
      check_work_budget("keep_trace of " + n(trace.samples_per_run) + " samples", trace);
    } catch (const std::invalid_argument& e) {
      return text << e.what() << "; set keep_trace = false and read the samples with an Observer",
             fail();
    }
  }
  return true;
}

Window SimulateOptions::effective_window() const {
  if (window_set) return window;
  return Window{t0 + 0.5 * (tf - t0), tf};
}

long SimulateOptions::sample_count() const {
  // t_k = t0 + kΔ < tf: count from k, never by summing Δ (no drift).
  long count = static_cast<long>(std::ceil((tf - t0) / dt));
  while (count > 0 && t0 + static_cast<double>(count - 1) * dt >= tf) --count;
  while (t0 + static_cast<double>(count) * dt < tf) ++count;
  return count;
}

double mssre(const std::vector<Sample>& trace, const Window& window) {
  double worst = -1.0;
  for (const auto& s : trace)
    if (s.t >= window.t_begin && s.t < window.t_end) worst = std::max(worst, s.residual);
  return worst < 0 ? std::numeric_limits<double>::quiet_NaN() : worst;
}

std::string Summary::brief_report() const {
  TextStream out;
  out << std::setprecision(4);
  out << "tvsolve: " << to_string(status) << " — " << message_line(message) << "\n";
  out << "  problem " << problem << ", stepper " << stepper << " (backend " << backend
      << "), noise " << disturbance << ", dt " << dt << "\n";
  out << "  samples " << samples << ", updates " << steps << "\n";
  out << "  MSSRE " << std::scientific << mssre << std::defaultfloat << " over t in ["
      << window.t_begin << ", " << window.t_end << ") (" << window_samples << " samples)\n";
  out << "  ACTPU " << std::scientific << actpu << " s, wall " << wall_seconds << " s";
  if (solver_iterations > 0)
    out << std::defaultfloat << "\n  solver iterations " << solver_iterations << " ("
        << static_cast<double>(solver_iterations) / static_cast<double>(std::max(steps, 1L))
        << " per update, at most " << max_solver_iterations << ")";
  return out.str();
}

void PositionLevel::start(Stepper& stepper, const Eigen::VectorXd& x0) {
  workspace_ = problem_.make_workspace();
  stepper.reset(problem_, x0, workspace_);
  x_k_ = x0;
}

StepReport PositionLevel::advance(Stepper& stepper, long, double t, double dt,
                                  const Eigen::Ref<const Eigen::VectorXd>& d_k, bool last) {
  x_k_ = stepper.x();
  if (last) {  // the last sample is measured, not followed by an update
    StepReport report;
    report.residual_norm = stepper.residual_norm(t);
    return report;
  }
  return stepper.step(t, dt, d_k);  // e_k is measured inside the step, before the update
}

void check_serves_distribution(const Problem& problem, const Stepper& stepper) {
  const Distribution* distribution = problem.distribution();
  std::string why;
  if (distribution && distribution->ranks() > 1 && !stepper.serves_distributed(&why))
    throw std::invalid_argument("stepper '" + stepper.name() + "' cannot run problem '" +
                                problem.name() + "' spread over " +
                                std::to_string(distribution->ranks()) + " processes: " + why);
}

namespace {

using Clock = std::chrono::steady_clock;

RunStatus status_of_failed_step(const StepReport& report) {
  if (report.evaluation_failed) return RunStatus::EvaluationFailed;
  if (report.limit_blocked) return RunStatus::JointLimit;
  switch (report.status) {
    case FactorStatus::NonFinite: return RunStatus::NonFinite;
    case FactorStatus::NotConverged: return RunStatus::NotConverged;
    case FactorStatus::OutOfMemory: return RunStatus::OutOfMemory;
    default: return RunStatus::Singular;
  }
}

// ‖f(0, t0)‖, the residual of doing nothing: half of the problem's own scale for the
// divergence rule (SimulateOptions::divergence_growth). 0 where f cannot be evaluated at 0 on
// every rank, or is not finite there.
double residual_of_zero(const Problem& problem, double t0) {
  Evaluation at_zero;
  bool evaluated = false;
  try {
    prepare_evaluation(problem, at_zero);  // a sparse problem writes into its pattern
    problem.evaluate(Eigen::VectorXd::Zero(problem.cols()), t0, EvalRequest{}, at_zero);
    evaluated = !at_zero.failed && at_zero.f.size() == problem.rows();
  } catch (const std::exception&) {  // a problem that cannot start at 0: no scale from there
  }
  if (!on_all_ranks(problem, evaluated)) return 0.0;
  const double r = problem.norm(at_zero.f);
  return std::isfinite(r) ? r : 0.0;
}

// What ran out: an OutOfMemory names it; a plain std::bad_alloc (Eigen's, the standard
// library's) is named by where it was thrown.
std::string out_of_memory_text(const std::bad_alloc& e, const char* where, const Stepper& stepper,
                               const Formulation& formulation) {
  if (dynamic_cast<const OutOfMemory*>(&e)) return e.what();
  return std::string("out of memory (") + e.what() + ") " + where + " (stepper " + stepper.name() +
         ", backend " + stepper.backend_name() + ", problem " + formulation.describe() + " with " +
         std::to_string(global_cols(formulation.problem())) + " unknowns)";
}

// Why a run stopped at a fold: the estimate, the tolerance, and the problem's parameters there.
std::string fold_text(const Problem& problem, const StepReport& report, double tolerance,
                      double t) {
  TextStream why;
  why << std::setprecision(6) << "a fold ahead: the smallest singular value of J, estimated at "
      << report.smallest_singular_value << ", reached the fold tolerance " << tolerance;
  const std::string parameters = problem.parameters_at(t);
  if (!parameters.empty()) why << " (" << parameters << ")";
  return why.str();  // the recorder adds the sample and t
}

// x − x is 0 for a finite x and NaN otherwise: one vectorized sum instead of
// a test per entry (allFinite()).
bool all_finite(const Eigen::VectorXd& v) { return (v.array() - v.array()).sum() == 0.0; }

// The bookkeeping of one run: trace, observers, window maximum, stop reason.
// Nothing here allocates per sample once the trace is reserved, and text is
// made only when the run stops. The observers' time is measured (to leave it
// out of ACTPU) only when there are observers: a clock read costs tens of ns.
class Recorder {
 public:
  // A resumed run starts from the summary so far.
  Recorder(Result& result, const SimulateOptions& options, const std::vector<Observer*>& observers,
           const RunState* from, const Problem& problem)
      : result_(result),
        options_(options),
        problem_(problem),
        observers_(observers),
        window_(options.effective_window()) {
    // The scale of a resumed run is the first run's; a new run's is fixed at its first sample.
    if (options.divergence_growth > 0 && (!from || from->residual_scale < 0))
      zero_residual_ = residual_of_zero(problem, options.t0);
    const long first = from ? from->next_sample : 0;
    if (options.keep_trace)
      result_.trace.reserve(static_cast<std::size_t>(options.sample_count() - first));
    if (!from) return;
    Summary& s = result_.summary;
    s.samples = from->samples;
    s.window_samples = from->window_samples;
    s.solver_iterations = from->solver_iterations;
    s.max_solver_iterations = from->max_solver_iterations;
    worst_ = from->window_max;
    scale_ = from->residual_scale;
    resumed_at_ = first;
  }

  double window_max() const { return worst_; }
  double residual_scale() const { return scale_; }

  // False when the run must stop at this sample (its status and reason are then set).
  bool record(const Sample& sample, const Eigen::VectorXd& state) {
    Summary& s = result_.summary;
    if (options_.keep_trace) result_.trace.push_back(sample);
    if (!observers_.empty()) {
      const auto start = Clock::now();
      for (Observer* o : observers_) o->on_sample(sample, state);
      observer_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
    }
    ++s.samples;
    const double r = sample.residual;
    if (std::isfinite(r) && sample.t >= window_.t_begin && sample.t < window_.t_end) {
      worst_ = std::max(worst_, r);
      ++s.window_samples;
    }
    // r is global already; the state's finiteness is agreed on by every rank.
    if (!std::isfinite(r) || !on_all_ranks(problem_, all_finite(state)))
      return stop(RunStatus::NonFinite, "residual or state is not finite", sample);
    if (r > options_.divergence_threshold) {
      TextStream why;
      why << std::setprecision(17) << "residual " << r << " exceeds " << options_.divergence_threshold;
      return stop(RunStatus::Diverged, why.str(), sample);
    }
    if (scale_ < 0) scale_ = std::max(r, zero_residual_);  // the run's first sample
    if (options_.divergence_growth > 0 && scale_ > 0 && r > options_.divergence_growth * scale_) {
      TextStream why;
      why << std::setprecision(6) << "residual " << r << " grew past divergence-growth "
          << options_.divergence_growth << " times the problem's scale " << scale_
          << " (the larger of |f(x0, t0)| and |f(0, t0)|)";
      return stop(RunStatus::Diverged, why.str(), sample);
    }
    return true;
  }

  bool stop(RunStatus status, const std::string& why, const Sample& at) {
    TextStream text;
    text << why << " at k = " << at.k << ", t = " << at.t;
    result_.summary.status = status;
    reason_ = text.str();
    return false;
  }

  double observer_seconds() const { return observer_seconds_; }

  void finish(long steps, double update_seconds, double wall_seconds) {
    Summary& s = result_.summary;
    s.steps = steps;
    s.mssre = worst_ < 0 ? std::numeric_limits<double>::quiet_NaN() : worst_;
    s.actpu = steps > 0 ? update_seconds / static_cast<double>(steps) : 0.0;
    s.wall_seconds = wall_seconds;
    if (s.status == RunStatus::Completed) {
      TextStream done;
      done << "all " << s.samples << " samples of t in [" << options_.t0 << ", " << options_.tf
           << ") computed";
      s.message = done.str();
    } else {
      s.message = reason_ + "; kept the " + std::to_string(s.samples) + " samples computed so far";
    }
    if (resumed_at_ > 0) s.message += " (resumed at k = " + std::to_string(resumed_at_) + ")";
    for (Observer* o : observers_) o->on_finish(s);
  }

 private:
  Result& result_;
  const SimulateOptions& options_;
  const Problem& problem_;
  const std::vector<Observer*>& observers_;
  const Window window_;
  double worst_ = -1.0;
  double zero_residual_ = 0.0;  // ‖f(0, t0)‖ of a new run
  double scale_ = -1.0;         // RunState::residual_scale
  long resumed_at_ = 0;
  double observer_seconds_ = 0.0;
  std::string reason_;
};

// The run's state before sample k, for a checkpoint.
RunState progress_before(long k, const Stepper& stepper, Formulation& formulation,
                         const Summary& s, double window_max, double residual_scale,
                         double update_seconds,
                         double wall_seconds) {
  RunState p;
  p.next_sample = k;
  p.stepper = stepper.save();
  if (const ProblemWorkspace* ws = formulation.workspace())
    formulation.problem().save_workspace(*ws, p.problem_state);
  p.samples = s.samples;
  p.window_samples = s.window_samples;
  p.window_max = window_max;
  p.residual_scale = residual_scale;
  p.solver_iterations = s.solver_iterations;
  p.max_solver_iterations = s.max_solver_iterations;
  p.update_seconds = update_seconds;
  p.wall_seconds = wall_seconds;
  return p;
}

double seconds_since(const Clock::time_point& start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The one driver loop; `from` continues a run from its progress.
Result drive(Formulation& formulation, Stepper& stepper, const Disturbance& disturbance,
             const Eigen::VectorXd& x0, const SimulateOptions& options,
             const std::vector<Observer*>& observers, const RunState* from) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("simulate: " + why);
  if ((options.checkpoint || from) && !formulation.resumable())
    throw std::invalid_argument("simulate: the formulation of " + formulation.describe() +
                                " keeps state outside the stepper and cannot be checkpointed");
  // Each rank holds only its block: a checkpoint file would need every rank's.
  const Distribution* distribution = formulation.problem().distribution();
  if ((options.checkpoint || from) && distribution && distribution->ranks() > 1)
    throw std::invalid_argument("simulate: a run spread over " +
                                std::to_string(distribution->ranks()) +
                                " processes cannot be checkpointed or resumed");
  check_serves_distribution(formulation.problem(), stepper);
  const Eigen::Index first_row = distribution ? distribution->layout().first_row : 0;
  const long count = options.sample_count();
  const long first = from ? from->next_sample : 0;
  const auto wall_start = Clock::now();
  try {
    formulation.start(stepper, x0);
  } catch (const std::bad_alloc& e) {  // the backend's analysis of J, the problem's workspace
    throw OutOfMemory(out_of_memory_text(e, "starting the run", stepper, formulation));
  }
  if (from) {
    stepper.restore(from->stepper);
    if (ProblemWorkspace* ws = formulation.workspace())
      formulation.problem().restore_workspace(*ws, from->problem_state);
    else if (!from->problem_state.empty())
      throw std::invalid_argument("resume: the saved problem state has no workspace to go to");
  }
  // The fold watch of the equation the stepper solves, which it estimates σ_min(J_k) for.
  const FoldWatch watch = stepper.problem().fold_watch();
  if (watch.tolerance > 0 && !stepper.estimates_smallest_singular_value())
    throw std::invalid_argument("stepper '" + stepper.name() + "' cannot watch problem '" +
                                stepper.problem().name() +
                                "' for its fold: it estimates no smallest singular value of J; "
                                "set the problem's fold tolerance to 0 to run without the watch");
  if (stepper.problem().limits_steps() && !stepper.applies_step_limits())
    throw std::invalid_argument("stepper '" + stepper.name() + "' cannot keep problem '" +
                                stepper.problem().name() +
                                "' within its bounds: it takes no update through the problem's "
                                "limit_step; set the problem's limits to off to run without them");
  Result result;
  Summary& s = result.summary;
  s.problem = formulation.describe();
  s.stepper = stepper.name();
  s.backend = stepper.backend_name();
  s.disturbance = disturbance.describe();
  s.status = RunStatus::Completed;
  s.dt = options.dt;
  s.window = options.effective_window();
  for (Observer* o : observers) o->on_start(formulation.problem(), options);
  Recorder recorder(result, options, observers, from, formulation.problem());

  const double scale = injection_factor(options.injection, options.dt);
  const bool noisy = !disturbance.is_zero();
  Eigen::VectorXd term = Eigen::VectorXd::Zero(formulation.equation_rows());
  const double update_before = from ? from->update_seconds : 0.0;
  const double wall_before = from ? from->wall_seconds : 0.0;
  // ACTPU: the loop's time less the observers', the checkpoints' and the last sample's (a
  // measurement, not an update), so that no sample pays for two clock reads.
  double not_updating_seconds = 0.0;
  const auto loop_start = Clock::now();
  auto update_seconds = [&] {
    return update_before + std::max(0.0, seconds_since(loop_start) - not_updating_seconds -
                                              recorder.observer_seconds());
  };
  auto save = [&](long k) {
    const auto save_start = Clock::now();
    options.checkpoint(progress_before(k, stepper, formulation, s, recorder.window_max(),
                                       recorder.residual_scale(), update_seconds(),
                                       wall_before + seconds_since(wall_start)));
    not_updating_seconds += seconds_since(save_start);
  };

  const auto poll_every = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::max(0.0, options.poll_seconds)));
  auto next_poll = loop_start + poll_every;
  bool polled_stop = false;
  for (long k = first; k < count; ++k) {
    const double t = options.t0 + static_cast<double>(k) * options.dt;  // from k: no drift
    const bool last = k + 1 == count;
    if (options.poll && !polled_stop) {
      const auto now = Clock::now();
      if (now >= next_poll) {
        const auto poll_start = now;
        polled_stop = options.poll();
        next_poll = Clock::now() + poll_every;
        not_updating_seconds += seconds_since(poll_start);
      }
    }
    bool interrupted =
        polled_stop || (options.interrupt && options.interrupt->load(std::memory_order_relaxed));
    // A signal reaches the ranks at different samples: they stop at the same one.
    if ((options.interrupt || options.poll) && distribution)
      interrupted = !distribution->all(!interrupted);
    if (interrupted) {
      if (options.checkpoint) save(k);
      recorder.stop(RunStatus::Interrupted, "interrupted before the sample", Sample{k, t, 0.0});
      break;
    }
    if (options.checkpoint && options.checkpoint_every > 0 && k > first &&
        k % options.checkpoint_every == 0)
      save(k);
    if (noisy && !last) {
      disturbance.evaluate_rows(k, t, first_row, term);  // this rank's rows of ω
      term *= scale;
    }
    const auto last_start = last ? Clock::now() : loop_start;
    StepReport report;
    try {
      report = formulation.advance(stepper, k, t, options.dt, term, last);
    } catch (const std::bad_alloc& e) {
      // In one process a status, with the samples so far. Across ranks one may have run out
      // alone while the others wait in a collective call: the error goes on, to stop them all.
      if (distribution && distribution->ranks() > 1) throw;
      recorder.stop(RunStatus::OutOfMemory,
                    out_of_memory_text(e, "in the update", stepper, formulation), Sample{k, t, 0.0});
      break;
    }
    if (last) not_updating_seconds += seconds_since(last_start);
    s.solver_iterations += report.solve.iterations;
    s.max_solver_iterations = std::max(s.max_solver_iterations, report.solve.iterations);
    const Sample sample{k, t, report.residual_norm, report.solve.iterations};
    if (!recorder.record(sample, formulation.state()) || last) break;
    if (!report.updated) {
      recorder.stop(status_of_failed_step(report), report.message, sample);
      break;
    }
    if (watch.tolerance > 0 && report.smallest_singular_value <= watch.tolerance) {
      recorder.stop(RunStatus::Fold, fold_text(stepper.problem(), report, watch.tolerance, t),
                    sample);
      break;
    }
  }
  const double updating = update_seconds();
  // The state of the last sample measured (the formulation keeps it).
  if (s.samples > 0) result.x_final = formulation.state();
  recorder.finish(stepper.steps(), updating, wall_before + seconds_since(wall_start));
  return result;
}

}  // namespace

Result simulate(Formulation& formulation, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers) {
  return drive(formulation, stepper, disturbance, x0, options, observers, nullptr);
}

void check_progress(const SimulateOptions& options, const RunState& progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("resume: " + why);
  const long count = options.sample_count();
  const auto bad = [](const std::string& what) {
    return std::invalid_argument("resume: the saved progress " + what);
  };
  if (progress.next_sample < 0 || progress.next_sample >= count)
    throw bad("continues at sample " + std::to_string(progress.next_sample) +
              ", outside the run's " + std::to_string(count) + " samples");
  if (progress.samples != progress.next_sample || progress.window_samples < 0 ||
      progress.window_samples > progress.samples || progress.solver_iterations < 0)
    throw bad("has inconsistent sample counts");
  // Iterations are ≥ 0 per update: the most in one is 0 exactly when their sum is.
  if (progress.max_solver_iterations < 0 ||
      progress.max_solver_iterations > progress.solver_iterations ||
      (progress.max_solver_iterations == 0) != (progress.solver_iterations == 0))
    throw bad("has inconsistent solver iteration counts");
  if (!(progress.window_max == -1.0 || progress.window_max >= 0) ||
      !(progress.update_seconds >= 0) || !(progress.wall_seconds >= 0) ||
      !(progress.residual_scale == -1.0 ||
        (progress.residual_scale >= 0 && std::isfinite(progress.residual_scale))))
    throw bad("has a negative or non-finite summary value");
}

Result resume(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
              const SimulateOptions& options, const RunState& progress,
              const std::vector<Observer*>& observers) {
  check_progress(options, progress);
  const auto bad = [](const std::string& what) {
    return std::invalid_argument("resume: the saved progress " + what);
  };
  if (progress.stepper.x.size() != problem.cols())
    throw bad("has " + std::to_string(progress.stepper.x.size()) + " unknowns, problem '" +
              problem.name() + "' has " + std::to_string(problem.cols()));
  PositionLevel formulation(problem);
  return drive(formulation, stepper, disturbance, progress.stepper.x, options, observers,
               &progress);
}

Result simulate(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers) {
  PositionLevel formulation(problem);
  return simulate(formulation, stepper, disturbance, x0, options, observers);
}

}  // namespace tvsolve
