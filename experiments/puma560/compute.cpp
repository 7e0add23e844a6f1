// PUMA 560's runs: every (level, method, noise) case with its trajectory, and
// the sweep of MNI against the seed's noises scaled down.
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/problems/tracking.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve::experiments {
namespace {

const char* const kPaperMethods[] = {"MNI", "ZNN", "NRI"};
const char* const kNoiseKeys[] = {"zero", "constant", "linear", "random"};

std::size_t noise_index(const Puma560Options& o, const std::string& key) {
  for (std::size_t i = 0; i < o.noises.size(); ++i)
    if (o.noises[i].key == key) return i;
  throw std::invalid_argument("puma560: no noise with key '" + key +
                              "', which its assessment needs (zero, constant, linear, random)");
}

// ω at which the error crosses the bound, interpolated on log-log axes between
// the last scale that meets it and the next; NaN when even the smallest fails,
// +inf when the largest meets it.
double crossing(const Puma560Options& o, double omega, const std::vector<double>& errors) {
  auto meets = [&o](double e) { return std::isfinite(e) && e < o.bound; };
  if (!meets(errors[0])) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 1; i < errors.size(); ++i) {
    if (meets(errors[i])) continue;
    const double x0 = std::log(o.scales[i - 1]), x1 = std::log(o.scales[i]);
    const double y0 = std::log(errors[i - 1]);
    const double y1 = std::isfinite(errors[i]) ? std::log(errors[i]) : y0 + 10.0;
    return omega * std::exp(x0 + (std::log(o.bound) - y0) * (x1 - x0) / (y1 - y0));
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

std::string PumaNoise::spec(double scale) const {
  TextStream text;
  text.precision(12);
  text << kind;
  if (a != 0.0 || b >= 0.0) text << ':' << a * scale;
  if (b >= 0.0) text << ',' << b * scale;
  return text.str();
}

const TrackingRun& Puma560Results::run(Level level, const std::string& method,
                                       const std::string& noise) const {
  return runs.at(level == Level::Position ? 0 : 1)
      .at(method_index(options.methods, method, "puma560"))
      .at(noise_index(options, noise));
}

double Puma560Results::paper_seconds(const std::string& method, const std::string& noise) const {
  for (std::size_t m = 0; m < 3; ++m)
    if (method == kPaperMethods[m])
      return options.paper_seconds.at(m).at(noise_index(options, noise));
  return std::numeric_limits<double>::quiet_NaN();
}

TrackingRun run_puma560_case(const Plugins& plugins, const Problem& problem,
                             const Puma560Options& options, const Method& method,
                             const PumaNoise& noise, Level level, double scale) {
  TrackingCase c;
  c.method = method;
  c.gains.set("theta", options.gain).set("eta", options.gain);
  c.noise = noise.spec(scale);
  c.dt = options.dt;
  c.tf = options.duration;
  c.level = level;
  c.injection = options.injection;
  return run_tracking_case(plugins, problem, *problem.tracked_path(), c, options);
}

Puma560Results compute_puma560(const Plugins& plugins, const Puma560Options& o,
                               const Progress& progress) {
  for (const char* label : kPaperMethods) method_index(o.methods, label, "puma560");
  for (const char* key : kNoiseKeys) noise_index(o, key);
  if (o.scales.empty()) throw std::invalid_argument("puma560: the sweep needs at least one scale");
  const auto problem = arm_problem(plugins, "puma560-tricuspid", "tricuspid", o.duration, o.urdf);
  const Path& path = *problem->tracked_path();
  Puma560Results r;
  r.options = o;
  r.path = measure_path(path, o.dt, o.duration);
  r.path_scale = dynamic_cast<const CurvePath&>(path).placement().scale;
  r.reach = arm_reach(*problem);
  r.rows = problem->rows();
  r.joints = problem->cols();
  const std::size_t M = o.methods.size(), N = o.noises.size();
  r.runs.assign(2, std::vector<std::vector<TrackingRun>>(M, std::vector<TrackingRun>(N)));
  const long noisy_count = static_cast<long>(N) - 1;  // every noise but "zero" is swept
  RunCounter ran(progress, static_cast<long>(2 * M * N) + 2 * noisy_count *
                                                              static_cast<long>(o.scales.size()));
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t n = 0; n < N; ++n) {
        r.runs[f][m][n] =
            run_puma560_case(plugins, *problem, o, o.methods[m], o.noises[n], kPumaLevels[f]);
        ran();
      }

  const Method& mni = o.methods[method_index(o.methods, "MNI", "puma560")];
  std::vector<const PumaNoise*> noisy;
  for (const PumaNoise& n : o.noises)
    if (n.key != "zero") noisy.push_back(&n);
  r.sweep.assign(
      2, std::vector<std::vector<double>>(noisy.size(), std::vector<double>(o.scales.size())));
  for (std::size_t i = 0; i < o.scales.size(); ++i)
    for (int f = 0; f < 2; ++f)
      for (std::size_t n = 0; n < noisy.size(); ++n) {
        r.sweep[f][n][i] = max_error(
            run_puma560_case(plugins, *problem, o, mni, *noisy[n], kPumaLevels[f], o.scales[i]),
            0.0, o.duration);
        ran();
      }
  r.omega_star.assign(2, std::vector<double>(noisy.size()));
  for (int f = 0; f < 2; ++f)
    for (std::size_t n = 0; n < noisy.size(); ++n)
      r.omega_star[f][n] = crossing(o, noisy[n]->a, r.sweep[f][n]);
  return r;
}

}  // namespace tvsolve::experiments
