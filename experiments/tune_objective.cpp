#include "tune_objective.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve::tune_detail {

// What a run's score needs beyond its summary: the control effort
// Σ‖x_{k+1} − x_k‖ and the last excursion above the settling tolerance.
class RunMeasures final : public Observer {
 public:
  explicit RunMeasures(double tolerance) : tolerance_(tolerance) {}

  void on_start(const Problem&, const SimulateOptions& options) override {
    effort = 0.0;
    started_ = above_ = pending_ = false;
    window_ = options.effective_window();
    window_residuals.clear();
  }
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override {
    if (sample.t >= window_.t_begin && sample.t < window_.t_end)
      window_residuals.push_back(sample.residual);
    if (started_) effort += (x_k - previous_).norm();
    previous_ = x_k;
    started_ = true;
    last_residual = sample.residual;
    if (sample.residual > tolerance_) {
      above_ = pending_ = true;
      above_t_ = sample.t;
      above_residual_ = sample.residual;
    } else if (pending_) {
      next_residual_ = sample.residual;
      pending_ = false;
    }
  }

  // The time after t0 from which ‖e_k‖ stays within the tolerance, the
  // crossing interpolated in log ‖e‖ between the last sample above and the
  // next, so that it varies continuously with the gains; negative when the
  // run ends above the tolerance.
  double settling_time(double t0, double dt) const {
    if (!above_) return 0.0;
    if (pending_) return -1.0;
    const double fraction = next_residual_ > 0.0 ? std::log(above_residual_ / tolerance_) /
                                                       std::log(above_residual_ / next_residual_)
                                                 : 0.0;
    return above_t_ - t0 + dt * fraction;
  }

  double effort = 0.0;
  double last_residual = 0.0;
  std::vector<double> window_residuals;  // ‖e_k‖ of the samples in the MSSRE window

 private:
  double tolerance_;
  Window window_;
  Eigen::VectorXd previous_;
  bool started_ = false, above_ = false, pending_ = false;
  double above_t_ = 0.0, above_residual_ = 0.0, next_residual_ = 0.0;
};

struct Scorer::Scenario {
  std::unique_ptr<Disturbance> noise;
  std::string label;  // "constant:200 + uniform:0,2, seed 3"
};

Scorer::Scorer(const Plugins& plugins, const TuneOptions& options, std::vector<std::string> names,
               const std::vector<double>& start)
    : plugins_(plugins), options_(options), names_(std::move(names)) {
  RunSpec base = options.base;
  base.gains = gains_at(start);
  std::vector<std::vector<std::string>> noises;
  if (options.robust_noise.empty()) noises.push_back(base.noise);
  for (const std::string& alternative : options.robust_noise) {
    noises.push_back(base.noise);
    noises.back().push_back(alternative);
  }
  std::vector<std::uint64_t> seeds = options.robust_seeds;
  if (seeds.empty()) seeds.push_back(base.seed);
  for (const auto& noise : noises)
    for (std::uint64_t seed : seeds) {
      RunSpec spec = base;
      spec.noise = noise;
      spec.seed = seed;
      RunParts parts = make_run(plugins, spec);  // every check of the base run, once
      if (!problem_) {
        problem_ = std::move(parts.problem);
        x0_ = parts.x0;
      }
      std::string label;
      for (const auto& n : noise) label += (label.empty() ? "" : " + ") + n;
      scenarios_.push_back({std::move(parts.disturbance),
                            (label.empty() ? "zero" : label) + ", seed " + std::to_string(seed)});
    }
  backend_ = plugins.backend(base.backend, base.backend_settings);
  const SimulateOptions& o = base.options;
  const Window w = o.effective_window();
  for (long k = 0, count = o.sample_count(); k < count; ++k) {
    const double t = o.t0 + static_cast<double>(k) * o.dt;  // as simulate() makes t_k
    window_samples_ += t >= w.t_begin && t < w.t_end;
  }
}

Scorer::~Scorer() = default;

Config Scorer::gains_at(const std::vector<double>& gains) const {
  Config config = options_.base.gains;
  for (std::size_t i = 0; i < names_.size(); ++i) config.set(names_[i], format_number(gains[i]));
  return config;  // the exact values: format_number round-trips
}

double Scorer::settling_score(const RunMeasures& measures) const {
  const SimulateOptions& o = options_.base.options;
  double value = measures.settling_time(o.t0, o.dt);
  // Past the horizon, growing with how far above the tolerance the run ends:
  // a slope for the search where a plain settling time would be flat.
  if (value < 0.0)
    value = (o.tf - o.t0) *
            (1.0 + std::log10(measures.last_residual / options_.settling_tolerance));
  return value + options_.effort_weight * measures.effort;
}

std::size_t Scorer::term_count() const {
  const std::size_t per_run =
      options_.objective == TuneObjective::Mssre ? static_cast<std::size_t>(window_samples_) : 1;
  return per_run * scenarios_.size();
}

TuneEvaluation Scorer::evaluate(const std::vector<double>& gains, std::vector<double>& terms) {
  TuneEvaluation out;
  out.gains = gains;
  terms.clear();
  const std::size_t per_run = term_count() / scenarios_.size();
  std::unique_ptr<Stepper> stepper;
  try {
    stepper = plugins_.steppers.create(options_.base.stepper, gains_at(gains), backend_);
  } catch (const std::invalid_argument& e) {  // a rule stricter than its schema's ranges
    out.failed = out.refused = true;
    out.failure = e.what();
    out.objective = 2.0 * kFailedRunScore;
    terms.assign(term_count(), out.objective);
    return out;
  }
  SimulateOptions options = options_.base.options;
  options.keep_trace = false;
  const double expected = static_cast<double>(options.sample_count());
  RunMeasures measures(options_.settling_tolerance);
  for (const Scenario& scenario : scenarios_) {
    if (out.status == RunStatus::Interrupted) {  // the remaining scenarios are not run
      terms.resize(terms.size() + per_run, 2.0 * kFailedRunScore);
      continue;
    }
    const Result result = simulate(*problem_, *stepper, *scenario.noise, x0_, options, {&measures});
    ++runs_;
    const Summary& s = result.summary;
    if (s.status != RunStatus::Completed) {
      terms.resize(terms.size() + per_run,
                   kFailedRunScore * (2.0 - static_cast<double>(s.samples) / expected));
      if (!out.failed) {
        out.failed = true;
        out.status = s.status;
        out.failure = std::string(to_string(s.status)) + " (" + scenario.label + "): " + s.message;
      }
    } else if (options_.objective == TuneObjective::Mssre) {
      const double effort = options_.effort_weight * measures.effort;
      for (double r : measures.window_residuals) terms.push_back(r + effort);
    } else {
      terms.push_back(settling_score(measures));
    }
  }
  if (terms.size() != term_count())  // COBYLA reads exactly term_count() constraints
    throw std::logic_error("tune: " + std::to_string(terms.size()) + " objective terms, expected " +
                           std::to_string(term_count()));
  out.objective = *std::max_element(terms.begin(), terms.end());
  if (!std::isfinite(out.objective)) {  // never handed to the optimizer
    out.objective = 2.0 * kFailedRunScore;
    out.failed = true;
    out.failure = "the objective is not finite";
    for (double& t : terms)
      if (!std::isfinite(t)) t = out.objective;
  }
  return out;
}

std::string Scorer::describe() const {
  TextStream text;
  const SimulateOptions& o = options_.base.options;
  if (options_.objective == TuneObjective::Mssre) {
    const Window w = o.effective_window();
    text << "MSSRE over t in [" << format_number(w.t_begin) << ", " << format_number(w.t_end)
         << ")";
  } else {
    text << "settling time to " << format_number(options_.settling_tolerance);
  }
  if (options_.effort_weight > 0.0)
    text << " + " << format_number(options_.effort_weight) << " * control effort";
  if (scenarios_.size() > 1) text << ", worst case over " << scenarios_.size() << " scenarios";
  return text.str();
}

}  // namespace tvsolve::tune_detail
