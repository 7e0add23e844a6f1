// The butterfly's runs: every method under each condition, position level.
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/problems/tracking.hpp"

#include <sstream>

namespace tvsolve::experiments {

const TrackingRun& SerialButterflyResults::run(int condition, const std::string& method) const {
  return runs.at(condition).at(method_index(options.methods, method, "serial-butterfly"));
}

SerialButterflyResults compute_serial_butterfly(const Plugins& plugins,
                                                const SerialButterflyOptions& o,
                                                const Progress& progress) {
  for (const char* label : {"DTNSNS", "NRIS", "ZDES", "ZDTS"})
    method_index(o.methods, label, "serial-butterfly");
  const auto problem = plugins.problem("serial-butterfly", Config().set("T", o.duration));
  const auto& arm = dynamic_cast<const PositionTrackingProblem&>(*problem);
  const auto& curve_path = dynamic_cast<const CurvePath&>(arm.path());
  SerialButterflyResults r;
  r.options = o;
  r.path = measure_path(arm.path(), o.dt, o.duration);
  r.path_scale = curve_path.placement().scale;
  r.phi_max = curve_path.timing().phi_max;
  r.reach = reach_bound(arm.chain());
  r.home = problem->default_initial_state();
  r.lower = arm.chain().lower_limits();
  r.upper = arm.chain().upper_limits();
  r.rows = problem->rows();
  TextStream bias;
  bias.precision(17);
  bias << "constant:" << o.bias;
  RunCounter ran(progress, static_cast<long>(std::size(kButterflyConditions) * o.methods.size()));
  for (const ButterflyCondition& condition : kButterflyConditions) {
    std::vector<TrackingRun> row;
    for (const Method& method : o.methods) {
      TrackingCase c;
      c.method = method;
      c.gains.set("a1", o.a1).set("a2", o.a2).set("eta", o.a2);
      c.noise = condition.biased ? bias.str() : "zero";
      // the raw condition is a diagnostic of its own; the others follow the run's convention
      c.injection = condition.injection == NoiseInjection::Raw ? NoiseInjection::Raw : o.injection;
      c.dt = o.dt;
      c.tf = o.duration;
      row.push_back(run_tracking_case(plugins, *problem, arm.path(), c, o));
      ran();
    }
    r.runs.push_back(std::move(row));
  }
  return r;
}

}  // namespace tvsolve::experiments
