// The two studies' runs: one ladder, every stepper at every rung (and, for a
// random noise, every seed), each run owning its stepper.
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/work_budget.hpp"

#include "tvsolve/experiments/claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve::experiments {
namespace {

// The case of one stepper: the gains its schema declares, the backend, horizon, window, noise.
StudyCase study_case(const Plugins& plugins, const StudyOptions& o, const std::string& stepper) {
  StudyCase c;
  c.stepper = stepper;
  c.backend = o.run.backend;
  c.backend_settings = o.run.backend_settings;
  const Schema& schema = plugins.steppers.schema(stepper);
  for (const auto& [key, value] : o.run.gains.entries())
    if (schema.find(key)) c.gains.set(key, value);
  c.noise = o.run.noise;
  c.seed = o.run.seed;
  c.options.t0 = o.run.options.t0;
  c.options.tf = o.run.options.tf;
  c.options.injection = o.run.options.injection;
  c.options.window_set = o.run.options.window_set;
  c.options.window = o.run.options.window;
  c.options.interrupt = o.run.options.interrupt;  // how the caller stops the runs
  c.options.poll = o.run.options.poll;
  // A study drives the noise (or dt) far past the problem's own scale on purpose, to measure the
  // response there: its runs keep the absolute divergence-threshold only, not the growth rule.
  c.options.divergence_growth = 0;
  std::string why;
  if (!c.options.IsValid(&why)) throw std::invalid_argument(why);
  plugins.stepper(c.stepper, c.gains, c.backend, c.backend_settings);  // bad gains: now
  return c;
}

// "mni (theta = 0.25)": the stepper and the gains it took, in its schema's order.
std::string label(const Plugins& plugins, const StudyCase& c) {
  std::string gains;
  for (const Setting& s : plugins.steppers.schema(c.stepper).settings())
    if (c.gains.has(s.key))
      gains +=
          (gains.empty() ? "" : ", ") + s.key + " = " + number_text(c.gains.get_double(s.key, 0));
  return gains.empty() ? c.stepper : c.stepper + " (" + gains + ")";
}

StudyResults start(const Plugins& plugins, const StudyOptions& o, const std::string& kind,
                   std::unique_ptr<Problem>& problem) {
  if (o.steppers.empty()) throw std::invalid_argument(kind + " study: no stepper to study");
  problem = plugins.problem(o.run.problem, o.run.problem_settings);
  StudyResults r;
  r.kind = kind;
  r.problem = problem->name();
  r.rows = problem->rows();
  r.cols = problem->cols();
  return r;
}

// Samples of one run over [t0, tf) at `dt` (0 where the span or dt is invalid: the run's
// own check names that).
double samples_of(const StudyOptions& o, double dt) {
  return dt > 0 ? std::max(0.0, std::ceil((o.run.options.tf - o.run.options.t0) / dt)) : 0.0;
}

// A study is refused up front when its runs together exceed the work budget
// (work_budget.hpp), with the estimate: `--count 60` or `--seeds 1e6` is a slip.
void check_study_work(const std::string& kind, const StudyOptions& o, double runs_per_stepper,
                      double samples) {
  WorkEstimate w;
  w.runs = static_cast<double>(o.steppers.size()) * runs_per_stepper;
  w.samples_per_run = runs_per_stepper > 0 ? samples / runs_per_stepper : 0.0;
  check_work_budget(kind + " study", w);
}

}  // namespace

const StudyOptions& StudyResults::common() const {
  if (kind == "order") return order;
  return noise;
}

std::string StudyResults::stem() const {
  return common().name.empty() ? "study-" + kind + "-" + common().run.problem : common().name;
}

RunStatus StudyResults::first_failure() const {
  for (const StudySeries& s : series)
    for (RunStatus status : s.status)
      if (status != RunStatus::Completed) return status;
  return RunStatus::Completed;
}

StudyResults compute_order_study(const Plugins& plugins, const OrderStudyOptions& o,
                                 const Progress& progress) {
  if (o.count < 5)
    throw std::invalid_argument("count = " + std::to_string(o.count) +
                                ": an order needs at least 5 values of dt");
  if (!(o.ratio > 0 && o.ratio < 1))
    throw std::invalid_argument("ratio = " + number_text(o.ratio) +
                                " must be in (0, 1): the ladder goes down from dt_max");
  // Σ_i span / (dt_max ratio^i) in closed form, before the ladder is held in memory.
  const double samples =
      samples_of(o, o.dt_max) * (std::pow(o.ratio, -o.count) - 1.0) / (1.0 / o.ratio - 1.0);
  check_study_work("order", o, o.count,
                   std::isfinite(samples) ? samples : std::numeric_limits<double>::max());
  const auto dts = geometric_ladder(o.dt_max, o.ratio, o.count);
  std::unique_ptr<Problem> problem;
  StudyResults r = start(plugins, o, "order", problem);
  r.order = o;
  std::vector<StudyCase> cases;
  for (const auto& stepper : o.steppers) cases.push_back(study_case(plugins, o, stepper));
  r.window = cases.front().options.effective_window();
  RunCounter ran(progress, static_cast<long>(cases.size() * dts.size()));
  for (const StudyCase& c : cases) {
    StudySeries s;
    s.stepper = c.stepper;
    s.label = label(plugins, c);
    for (const StudyPoint& p : sweep_sampling_period(plugins, *problem, c, dts)) {
      const bool done = p.summary.status == RunStatus::Completed;
      s.parameter.push_back(p.parameter);
      s.mssre.push_back(done ? p.summary.mssre : NAN);
      s.mean.push_back(s.mssre.back());
      s.status.push_back(p.summary.status);
    }
    ran(static_cast<long>(dts.size()));
    r.series.push_back(s);
  }
  return r;
}

StudyResults compute_noise_study(const Plugins& plugins, const NoiseStudyOptions& o,
                                 const Progress& progress) {
  if (o.count < 2)
    throw std::invalid_argument("count = " + std::to_string(o.count) + " must be at least 2");
  if (!(o.ratio > 1))
    throw std::invalid_argument("ratio = " + number_text(o.ratio) +
                                " must be > 1: the ladder goes up from magnitude_min");
  if (o.seeds < 1)
    throw std::invalid_argument("seeds = " + std::to_string(o.seeds) + " must be at least 1");
  instantiate_noise(o.noise_template, 1.0);  // refuses a template without {} before any run
  check_study_work("noise", o, static_cast<double>(o.count) * o.seeds,
                   static_cast<double>(o.count) * o.seeds * samples_of(o, o.dt));
  const auto magnitudes = geometric_ladder(o.magnitude_min, o.ratio, o.count);
  std::unique_ptr<Problem> problem;
  StudyResults r = start(plugins, o, "noise", problem);
  r.noise = o;
  std::vector<StudyCase> cases;
  for (const auto& stepper : o.steppers) {
    cases.push_back(study_case(plugins, o, stepper));
    cases.back().options.dt = o.dt;
  }
  r.window = cases.front().options.effective_window();
  RunCounter ran(progress, static_cast<long>(cases.size() * magnitudes.size()) * o.seeds);
  for (StudyCase& c : cases) {
    StudySeries s;
    s.stepper = c.stepper;
    s.label = label(plugins, c);
    s.parameter = magnitudes;
    s.mssre.assign(magnitudes.size(), 0.0);
    s.mean.assign(magnitudes.size(), 0.0);
    s.status.assign(magnitudes.size(), RunStatus::Completed);
    for (int k = 0; k < o.seeds; ++k) {
      c.seed = o.run.seed + static_cast<std::uint64_t>(k);
      const auto points = sweep_noise_magnitude(plugins, *problem, c, o.noise_template, magnitudes);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Summary& run = points[i].summary;
        if (run.status != RunStatus::Completed) s.status[i] = run.status;
        s.mssre[i] = std::max(s.mssre[i], run.mssre);
        s.mean[i] += run.mssre / o.seeds;
      }
      ran(static_cast<long>(magnitudes.size()));
    }
    for (std::size_t i = 0; i < magnitudes.size(); ++i)
      if (s.status[i] != RunStatus::Completed) s.mssre[i] = s.mean[i] = NAN;
    r.series.push_back(s);
  }
  return r;
}

}  // namespace tvsolve::experiments
