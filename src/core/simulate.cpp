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

Result simulate(const Problem& problem, Stepper& stepper, const Disturbance& disturbance,
                const Eigen::VectorXd& x0, const SimulateOptions& options,
                const std::vector<Observer*>& observers) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("simulate: " + why);
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();

  stepper.reset(problem, x0);
  Result result;
  Summary& s = result.summary;
  s.problem = problem.name();
  s.stepper = stepper.name();
  s.backend = stepper.backend().name();
  s.disturbance = disturbance.describe();
  s.dt = options.dt;
  s.window = options.effective_window();
  s.status = RunStatus::Completed;
  for (Observer* o : observers) o->on_start(problem, options);

  const long count = options.sample_count();
  if (options.keep_trace) result.trace.reserve(static_cast<std::size_t>(count));
  const double scale = options.injection == NoiseInjection::Raw ? 1.0 : options.dt;
  const bool noisy = !disturbance.is_zero();
  Eigen::VectorXd term = Eigen::VectorXd::Zero(problem.rows());
  double step_seconds = 0.0;
  double worst = -1.0;
  Eigen::VectorXd x_k(problem.cols());  // preallocated: no allocation per sample
  std::ostringstream stop;

  for (long k = 0; k < count; ++k) {
    const double t = options.t0 + static_cast<double>(k) * options.dt;
    const bool last = k + 1 == count;
    x_k = stepper.x();
    double residual;
    StepInfo info;
    if (last) {
      residual = stepper.residual_norm(problem, t);
    } else {
      if (noisy) {
        disturbance.evaluate(k, t, term);
        term *= scale;
      }
      const auto start = Clock::now();
      info = stepper.step(problem, t, options.dt, term);
      step_seconds += std::chrono::duration<double>(Clock::now() - start).count();
      residual = info.residual_norm;
    }

    const Sample sample{k, t, residual};
    if (options.keep_trace) result.trace.push_back(sample);
    for (Observer* o : observers) o->on_sample(sample, x_k);
    ++s.samples;
    result.x_final = x_k;
    if (std::isfinite(residual) && t >= s.window.t_begin && t < s.window.t_end) {
      worst = std::max(worst, residual);
      ++s.window_samples;
    }

    if (!std::isfinite(residual) || !x_k.allFinite()) {
      s.status = RunStatus::NonFinite;
      stop << "residual or iterate is not finite at k = " << k << ", t = " << t;
      break;
    }
    if (residual > options.divergence_threshold) {
      s.status = RunStatus::Diverged;
      stop << "residual " << residual << " exceeds " << options.divergence_threshold << " at k = " << k
           << ", t = " << t;
      break;
    }
    if (!last && !info.updated) {
      s.status = info.factor_status == FactorStatus::NonFinite ? RunStatus::NonFinite
                                                               : RunStatus::Singular;
      stop << "backend " << s.backend << " could not factorize J at k = " << k << ", t = " << t
           << " (" << to_string(info.factor_status) << ")";
      if (!stepper.backend().message().empty()) stop << ": " << stepper.backend().message();
      break;
    }
  }

  s.steps = stepper.steps();
  s.mssre = worst < 0 ? std::numeric_limits<double>::quiet_NaN() : worst;
  s.actpu = s.steps > 0 ? step_seconds / static_cast<double>(s.steps) : 0.0;
  s.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (s.status == RunStatus::Completed) {
    std::ostringstream done;
    done << "all " << s.samples << " samples of t in [" << options.t0 << ", " << options.tf
         << ") computed";
    s.message = done.str();
  } else {
    s.message = stop.str() + "; kept the " + std::to_string(s.samples) + " samples computed so far";
  }
  for (Observer* o : observers) o->on_finish(s);
  return result;
}

}  // namespace tvsolve
