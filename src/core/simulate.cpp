#include "tvsolve/simulate.hpp"

#include "tvsolve/config.hpp"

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
  }
  return "?";
}

NoiseInjection parse_noise_injection(const std::string& text) {
  if (text == "scaled") return NoiseInjection::ScaledBySamplingPeriod;
  if (text == "raw") return NoiseInjection::Raw;
  throw std::invalid_argument("noise injection '" + text + "' is unknown (known: scaled, raw)");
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
  }
  return "?";
}

bool SimulateOptions::IsValid(std::string* why) const {
  std::ostringstream text;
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
  std::ostringstream out;
  out << std::setprecision(4);
  out << "tvsolve: " << to_string(status) << " — " << message << "\n";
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
  stepper.reset(problem_, x0);
  x_k_ = x0;
}

StepReport PositionLevel::advance(Stepper& stepper, long, double t, double dt,
                                  const Eigen::Ref<const Eigen::VectorXd>& d_k, bool last) {
  x_k_ = stepper.x();
  if (last) {  // the last sample is measured, not followed by an update
    StepReport report;
    report.residual_norm = stepper.residual_norm(problem_, t);
    return report;
  }
  return stepper.step(problem_, t, dt, d_k);  // e_k is measured inside the step, before the update
}

namespace {

using Clock = std::chrono::steady_clock;

RunStatus status_of_failed_step(const StepReport& report) {
  if (report.evaluation_failed) return RunStatus::EvaluationFailed;
  switch (report.status) {
    case FactorStatus::NonFinite: return RunStatus::NonFinite;
    case FactorStatus::NotConverged: return RunStatus::NotConverged;
    default: return RunStatus::Singular;
  }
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
  Recorder(Result& result, const SimulateOptions& options, const std::vector<Observer*>& observers)
      : result_(result), options_(options), observers_(observers), window_(options.effective_window()) {
    if (options.keep_trace) result_.trace.reserve(static_cast<std::size_t>(options.sample_count()));
  }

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
    if (!std::isfinite(r) || !all_finite(state))
      return stop(RunStatus::NonFinite, "residual or state is not finite", sample);
    if (r > options_.divergence_threshold) {
      std::ostringstream why;
      why << std::setprecision(17) << "residual " << r << " exceeds " << options_.divergence_threshold;
      return stop(RunStatus::Diverged, why.str(), sample);
    }
    return true;
  }

  bool stop(RunStatus status, const std::string& why, const Sample& at) {
    std::ostringstream text;
    text << why << " at k = " << at.k << ", t = " << at.t;
    result_.summary.status = status;
    reason_ = text.str();
    return false;
  }

  double observer_seconds() const { return observer_seconds_; }

  void finish(long steps, double update_seconds, const Clock::time_point& wall_start) {
    Summary& s = result_.summary;
    s.steps = steps;
    s.mssre = worst_ < 0 ? std::numeric_limits<double>::quiet_NaN() : worst_;
    s.actpu = steps > 0 ? update_seconds / static_cast<double>(steps) : 0.0;
    s.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (s.status == RunStatus::Completed) {
      std::ostringstream done;
      done << "all " << s.samples << " samples of t in [" << options_.t0 << ", " << options_.tf
           << ") computed";
      s.message = done.str();
    } else {
      s.message = reason_ + "; kept the " + std::to_string(s.samples) + " samples computed so far";
    }
    for (Observer* o : observers_) o->on_finish(s);
  }

 private:
  Result& result_;
  const SimulateOptions& options_;
  const std::vector<Observer*>& observers_;
  const Window window_;
  double worst_ = -1.0;
  double observer_seconds_ = 0.0;
  std::string reason_;
};

}  // namespace

Result simulate(Formulation& formulation, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("simulate: " + why);
  const auto wall_start = Clock::now();
  formulation.start(stepper, x0);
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
  Recorder recorder(result, options, observers);

  const long count = options.sample_count();
  const double scale = options.injection == NoiseInjection::Raw ? 1.0 : options.dt;
  const bool noisy = !disturbance.is_zero();
  Eigen::VectorXd term = Eigen::VectorXd::Zero(formulation.equation_rows());
  // ACTPU: the loop's time less the observers' and the last sample's (a
  // measurement, not an update), so that no sample pays for two clock reads.
  double not_updating_seconds = 0.0;
  const auto loop_start = Clock::now();

  for (long k = 0; k < count; ++k) {
    const double t = options.t0 + static_cast<double>(k) * options.dt;  // from k: no drift
    const bool last = k + 1 == count;
    if (options.interrupt && options.interrupt->load(std::memory_order_relaxed)) {
      recorder.stop(RunStatus::Interrupted, "interrupted before the sample", Sample{k, t, 0.0});
      break;
    }
    if (noisy && !last) {
      disturbance.evaluate(k, t, term);
      term *= scale;
    }
    const auto last_start = last ? Clock::now() : loop_start;
    const StepReport report = formulation.advance(stepper, k, t, options.dt, term, last);
    if (last) not_updating_seconds += std::chrono::duration<double>(Clock::now() - last_start).count();
    s.solver_iterations += report.solve.iterations;
    s.max_solver_iterations = std::max(s.max_solver_iterations, report.solve.iterations);
    const Sample sample{k, t, report.residual_norm, report.solve.iterations};
    if (!recorder.record(sample, formulation.state()) || last) break;
    if (!report.updated) {
      recorder.stop(status_of_failed_step(report), report.message, sample);
      break;
    }
  }
  const double loop_seconds = std::chrono::duration<double>(Clock::now() - loop_start).count();
  const double update_seconds =
      std::max(0.0, loop_seconds - not_updating_seconds - recorder.observer_seconds());
  // The state of the last sample measured (the formulation keeps it).
  if (s.samples > 0) result.x_final = formulation.state();
  recorder.finish(stepper.steps(), update_seconds, wall_start);
  return result;
}

Result simulate(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers) {
  PositionLevel formulation(problem);
  return simulate(formulation, stepper, disturbance, x0, options, observers);
}

}  // namespace tvsolve
