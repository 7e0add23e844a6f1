// The platform's runs: every experiment, gap, injection and method.
#include "tvsolve/experiments/stewart.hpp"

#include "tvsolve/problems/stewart.hpp"

#include <stdexcept>

namespace tvsolve::experiments {
namespace {

std::size_t experiment_index(const StewartOptions& o, const std::string& key) {
  for (std::size_t i = 0; i < o.experiments.size(); ++i)
    if (o.experiments[i].key == key) return i;
  throw std::invalid_argument("stewart: no experiment with key '" + key +
                              "', which its assessment needs (bias, linear, random)");
}

}  // namespace

const StewartExperiment& StewartResults::experiment(const std::string& key) const {
  return options.experiments[experiment_index(options, key)];
}

const TrackingRun& StewartResults::run(const std::string& experiment, std::size_t gap,
                                       int injection, const std::string& method) const {
  return runs.at(experiment_index(options, experiment))
      .at(gap)
      .at(injection)
      .at(method_index(options.methods, method, "stewart"));
}

StewartResults compute_stewart(const Plugins& plugins, const StewartOptions& o,
                               const Progress& progress) {
  for (const char* label : {"DTNSNP", "NRIP", "ZDEP", "ZDTP"})
    method_index(o.methods, label, "stewart");
  for (const char* key : {"bias", "linear", "random"}) experiment_index(o, key);
  Config settings;
  settings.set("timing", "linear");  // seed 001's v = 0.6 t
  settings.set("T", o.duration);
  const auto problem =
      plugins.problem("stewart-cylinder", settings, plugins.backend(o.backend, o.backend_settings));
  const auto& platform = dynamic_cast<const StewartTrackingProblem&>(*problem);
  const auto& path = dynamic_cast<const CurvePath&>(platform.path());
  StewartResults r;
  r.options = o;
  r.leg = problem->default_initial_state()[0];
  r.path_width = measure_path(path, o.duration / 1000, o.duration).extent.x();
  r.path_scale = path.placement().scale;
  r.rate = path.timing().phi_max / path.timing().duration;
  const StewartPlatform& geometry = platform.platform();
  r.base_radius = geometry.base_anchor(0).head<2>().norm();
  r.platform_radius = geometry.platform_anchor(0).head<2>().norm();
  r.home_height = geometry.home().position.z() - geometry.base_anchor(0).z();
  r.rows = problem->rows();
  r.legs = problem->cols();
  long total = 0;
  for (const StewartExperiment& e : o.experiments)
    total += static_cast<long>(e.gaps.size() * std::size(kStewartInjections) * o.methods.size());
  RunCounter ran(progress, total);
  for (const StewartExperiment& e : o.experiments) {
    std::vector<std::vector<std::vector<TrackingRun>>> by_gap;
    for (double gap : e.gaps) {
      std::vector<std::vector<TrackingRun>> by_injection;
      for (NoiseInjection injection : kStewartInjections) {
        std::vector<TrackingRun> by_method;
        for (const Method& method : o.methods) {
          TrackingCase c;
          c.method = method;
          c.gains.set("a1", o.a1).set("a2", o.a2).set("eta", o.a2);
          c.noise = e.noise;
          // the first is the run's convention, the second the raw diagnostic
          c.injection = injection == NoiseInjection::Raw ? NoiseInjection::Raw : o.injection;
          c.dt = gap;
          c.tf = o.duration;
          by_method.push_back(run_tracking_case(plugins, *problem, path, c, o));
          ran();
        }
        by_injection.push_back(std::move(by_method));
      }
      by_gap.push_back(std::move(by_injection));
    }
    r.runs.push_back(std::move(by_gap));
  }
  return r;
}

}  // namespace tvsolve::experiments
