#include "tvsolve/experiments/study.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/work_budget.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

// Samples of one run over [t0, tf) at `dt`; 0 where they are not a count (the run's own check
// names a bad dt or span).
double samples_over(const SimulateOptions& o, double dt) {
  const double samples = std::ceil((o.tf - o.t0) / dt);
  return std::isfinite(samples) && samples > 0 ? samples : 0.0;
}

}  // namespace

std::vector<double> geometric_ladder(double first, double ratio, int count) {
  if (!(std::isfinite(first) && first > 0) || !(std::isfinite(ratio) && ratio > 0) ||
      ratio == 1.0 || count < 2) {
    TextStream text;
    text << "geometric ladder: need first > 0, ratio > 0, ratio != 1 and count >= 2, got first = "
         << first << ", ratio = " << ratio << ", count = " << count;
    throw std::invalid_argument(text.str());
  }
  // A ladder feeds one run per rung: more rungs than that are a slip, not a study.
  constexpr int kMaxRungs = 100000;
  if (count > kMaxRungs)
    throw std::invalid_argument("geometric ladder: count = " + std::to_string(count) +
                                " is more than the " + std::to_string(kMaxRungs) +
                                " rungs a ladder may have");
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(first * std::pow(ratio, i));
  if (!(std::isfinite(out.back()) && out.back() > 0))
    throw std::invalid_argument("geometric ladder: rung " + std::to_string(count) + " of " +
                                format_number(first) + " * " + format_number(ratio) + "^i is " +
                                format_number(out.back()) + ", not a positive finite number");
  return out;
}

LogLogFit fit_log_log(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_log_log: x and y differ in length");
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && x[i] > 0 && y[i] > 0) {
      lx.push_back(std::log10(x[i]));
      ly.push_back(std::log10(y[i]));
    }
  LogLogFit fit;
  fit.points = static_cast<int>(lx.size());
  if (fit.points < 2) return fit;
  const double n = fit.points;
  double mx = 0, my = 0;
  for (int i = 0; i < fit.points; ++i) {
    mx += lx[i] / n;
    my += ly[i] / n;
  }
  double sxx = 0, sxy = 0;
  for (int i = 0; i < fit.points; ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
  }
  if (sxx == 0) return fit;  // all x equal: no slope
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double ss = 0;
  for (int i = 0; i < fit.points; ++i) {
    const double r = ly[i] - (fit.intercept + fit.slope * lx[i]);
    ss += r * r;
  }
  fit.residual = std::sqrt(ss / n);
  return fit;
}

Summary run_steady_state(const Plugins& plugins, const Problem& problem, const StudyCase& study) {
  auto stepper = plugins.stepper(study.stepper, study.gains, study.backend, study.backend_settings);
  const auto disturbance = plugins.disturbance_sum(study.noise, study.seed);
  SimulateOptions options = study.options;
  options.keep_trace = false;
  return simulate(problem, *stepper, *disturbance, problem.default_initial_state(), options)
      .summary;
}

std::vector<StudyPoint> sweep_sampling_period(const Plugins& plugins, const Problem& problem,
                                              const StudyCase& study,
                                              const std::vector<double>& dts) {
  StudyCase c = study;
  c.options.window = study.options.effective_window();
  c.options.window_set = true;
  WorkEstimate work;
  work.runs = static_cast<double>(dts.size());
  double samples = 0;
  for (double dt : dts) samples += samples_over(study.options, dt);
  work.samples_per_run = work.runs > 0 ? samples / work.runs : 0;
  check_work_budget("sweep of " + std::to_string(dts.size()) + " values of dt", work);
  std::vector<StudyPoint> out;
  for (double dt : dts) {
    c.options.dt = dt;
    out.push_back({dt, run_steady_state(plugins, problem, c)});
  }
  return out;
}

std::string instantiate_noise(const std::string& noise_template, double magnitude) {
  const std::string hole = "{}";
  if (noise_template.find(hole) == std::string::npos)
    throw std::invalid_argument("noise template '" + noise_template +
                                "' has no {} for the magnitude (e.g. constant:{})");
  TextStream value;
  value.precision(17);
  value << magnitude;
  std::string out = noise_template;
  for (auto at = out.find(hole); at != std::string::npos;
       at = out.find(hole, at + value.str().size()))
    out.replace(at, hole.size(), value.str());
  return out;
}

std::vector<StudyPoint> sweep_noise_magnitude(const Plugins& plugins, const Problem& problem,
                                              const StudyCase& study,
                                              const std::string& noise_template,
                                              const std::vector<double>& magnitudes) {
  WorkEstimate work;
  work.runs = static_cast<double>(magnitudes.size());
  work.samples_per_run = samples_over(study.options, study.options.dt);
  check_work_budget("sweep of " + std::to_string(magnitudes.size()) + " noise magnitudes", work);
  std::vector<StudyPoint> out;
  for (double magnitude : magnitudes) {
    StudyCase c = study;
    c.noise.push_back(instantiate_noise(noise_template, magnitude));
    out.push_back({magnitude, run_steady_state(plugins, problem, c)});
  }
  return out;
}

LogLogFit fit_points(const std::vector<StudyPoint>& points) {
  std::vector<double> x, y;
  for (const auto& p : points)
    if (p.summary.status == RunStatus::Completed) {
      x.push_back(p.parameter);
      y.push_back(p.summary.mssre);
    }
  return fit_log_log(x, y);
}

}  // namespace tvsolve
