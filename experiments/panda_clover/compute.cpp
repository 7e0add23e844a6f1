// The Panda's runs: MNI and NRI, both levels, without noise and under the ramp.
#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/problems/tracking.hpp"

#include <sstream>

namespace tvsolve::experiments {

const TrackingRun& PandaCloverResults::run(Level level, const std::string& method,
                                           bool with_ramp) const {
  return runs.at(level == Level::Position ? 0 : 1)
      .at(method_index(options.methods, method, "panda-clover"))
      .at(with_ramp ? 1 : 0);
}

PandaCloverResults compute_panda_clover(const Plugins& plugins, const PandaCloverOptions& o,
                                        const Progress& progress) {
  for (const char* label : {"MNI", "NRI"}) method_index(o.methods, label, "panda-clover");
  const auto problem = arm_problem(plugins, "panda-clover", "four-leaf-clover", o.duration, o.urdf);
  const Path& path = *problem->tracked_path();
  PandaCloverResults r;
  r.options = o;
  TextStream ramp;  // ω = kΔ/T = t_k/T: λ = 1/T, v = 0
  ramp.precision(12);
  ramp << "linear:" << 1.0 / o.duration << ",0";
  r.ramp = ramp.str();
  r.path = measure_path(path, o.dt, o.duration);
  r.path_scale = dynamic_cast<const CurvePath&>(path).placement().scale;
  r.rows = problem->rows();
  arm_limits(*problem, r.lower, r.upper);
  r.runs.assign(
      2, std::vector<std::vector<TrackingRun>>(o.methods.size(), std::vector<TrackingRun>(2)));
  const Level levels[] = {Level::Position, Level::Velocity};
  RunCounter ran(progress, static_cast<long>(2 * o.methods.size() * 2));
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (int n = 0; n < 2; ++n) {
        TrackingCase c;
        c.method = o.methods[m];
        c.gains.set("theta", o.gain);
        c.noise = n == 0 ? "zero" : r.ramp;
        c.dt = o.dt;
        c.tf = o.duration;
        c.level = levels[f];
        c.injection = o.injection;
        r.runs[f][m][n] = run_tracking_case(plugins, *problem, path, c, o);
        ran();
      }
  return r;
}

}  // namespace tvsolve::experiments
