#include "tvsolve/simulate.hpp"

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
  }
  return "?";
}

bool SimulateOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  std::ostringstream text;
  if (!(std::isfinite(dt) && dt > 0)) {
    text << "dt = " << dt << " must be > 0";
    return fail(text.str());
  }
  if (!std::isfinite(t0) || !std::isfinite(tf)) return fail("t0 and tf must be finite");
  if (!(tf > t0)) {
    text << "tf = " << tf << " must be greater than t0 = " << t0;
    return fail(text.str());
  }
  if ((tf - t0) / dt > 1e9) return fail("(tf - t0) / dt exceeds 1e9 samples");
  if (window_set && !(window.t_end > window.t_begin)) {
    text << "window [" << window.t_begin << ", " << window.t_end << ") is empty";
    return fail(text.str());
  }
  if (!(divergence_threshold > 0)) return fail("divergence_threshold must be > 0");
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
  return out.str();
}

RunRecorder::RunRecorder(Result& result, const Problem& problem, const SimulateOptions& options,
                         const std::vector<Observer*>& observers)
    : result_(result), options_(options), observers_(observers), wall_start_(Clock::now()) {
  result_.summary.status = RunStatus::Completed;
  result_.summary.dt = options.dt;
  result_.summary.window = options.effective_window();
  if (options.keep_trace) result_.trace.reserve(static_cast<std::size_t>(options.sample_count()));
  for (Observer* o : observers_) o->on_start(problem, options);
}

bool RunRecorder::record(long k, double t, double residual, const Eigen::VectorXd& state) {
  Summary& s = result_.summary;
  const Sample sample{k, t, residual};
  if (options_.keep_trace) result_.trace.push_back(sample);
  for (Observer* o : observers_) o->on_sample(sample, state);
  ++s.samples;
  result_.x_final = state;
  if (std::isfinite(residual) && t >= s.window.t_begin && t < s.window.t_end) {
    worst_ = std::max(worst_, residual);
    ++s.window_samples;
  }
  std::ostringstream stop;
  if (!std::isfinite(residual) || !state.allFinite()) {
    s.status = RunStatus::NonFinite;
    stop << "residual or state is not finite at k = " << k << ", t = " << t;
  } else if (residual > options_.divergence_threshold) {
    s.status = RunStatus::Diverged;
    stop << "residual " << residual << " exceeds " << options_.divergence_threshold << " at k = " << k
         << ", t = " << t;
  }
  stop_ = stop.str();
  return stop_.empty();
}

bool RunRecorder::check_update(long k, double t, const StepInfo& info, const PseudoInverse& backend) {
  if (info.updated) return true;
  Summary& s = result_.summary;
  s.status = info.factor_status == FactorStatus::NonFinite ? RunStatus::NonFinite : RunStatus::Singular;
  std::ostringstream stop;
  stop << "backend " << backend.name() << " could not factorize J at k = " << k << ", t = " << t
       << " (" << to_string(info.factor_status) << ")";
  if (!backend.message().empty()) stop << ": " << backend.message();
  stop_ = stop.str();
  return false;
}

void RunRecorder::finish(long steps) {
  Summary& s = result_.summary;
  s.steps = steps;
  s.mssre = worst_ < 0 ? std::numeric_limits<double>::quiet_NaN() : worst_;
  s.actpu = steps > 0 ? update_seconds_ / static_cast<double>(steps) : 0.0;
  s.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  if (s.status == RunStatus::Completed) {
    std::ostringstream done;
    done << "all " << s.samples << " samples of t in [" << options_.t0 << ", " << options_.tf
         << ") computed";
    s.message = done.str();
  } else {
    s.message = stop_ + "; kept the " + std::to_string(s.samples) + " samples computed so far";
  }
  for (Observer* o : observers_) o->on_finish(s);
}

Result simulate(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("simulate: " + why);
  stepper.reset(problem, x0);
  Result result;
  Summary& s = result.summary;
  s.problem = problem.name();
  s.stepper = stepper.name();
  s.backend = stepper.backend().name();
  s.disturbance = disturbance.describe();
  RunRecorder recorder(result, problem, options, observers);

  const long count = options.sample_count();
  const double scale = options.injection == NoiseInjection::Raw ? 1.0 : options.dt;
  const bool noisy = !disturbance.is_zero();
  Eigen::VectorXd term = Eigen::VectorXd::Zero(problem.rows());
  Eigen::VectorXd x_k(problem.cols());  // preallocated: no allocation per sample

  for (long k = 0; k < count; ++k) {
    const double t = options.t0 + static_cast<double>(k) * options.dt;
    x_k = stepper.x();
    if (k + 1 == count) {  // the last sample is measured, not followed by an update
      recorder.record(k, t, stepper.residual_norm(problem, t), x_k);
      break;
    }
    if (noisy) {
      disturbance.evaluate(k, t, term);
      term *= scale;
    }
    const auto start = RunRecorder::Clock::now();
    const StepInfo info = stepper.step(problem, t, options.dt, term);
    recorder.add_update_time(
        std::chrono::duration<double>(RunRecorder::Clock::now() - start).count());
    // e_k was measured inside the step, before the update.
    if (!recorder.record(k, t, info.residual_norm, x_k)) break;
    if (!recorder.check_update(k, t, info, stepper.backend())) break;
  }
  recorder.finish(stepper.steps());
  return result;
}

}  // namespace tvsolve
