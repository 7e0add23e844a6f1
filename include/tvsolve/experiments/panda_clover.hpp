// Seed 000 Section V-B (Fig. 11) in simulation: the Franka Panda draws a
// four-leaf clover on a desk under the linear noise ω = kΔ/T, driven by MNI
// and by NRI, at position and at velocity level, with the joint limits watched.
//
//   compute_panda_clover → assess_panda_clover → render_panda_clover, as table1.hpp.
#pragma once

#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/tracking.hpp"

#include "tvsolve/report/report.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments {

struct PandaCloverOptions : ReproductionOptions {
  double dt = 0.01;
  double duration = 5.0;   // T
  double gain = 0.25;      // ϑ
  double tolerated = 1.5;  // MNI "tolerates" the noise: its error at most this × the noise-free one
  double pressed = 5.0;    // NRI's error "too large": at least this × MNI's
  std::string urdf;        // empty: the DH plugin; a file: the same task through it (arm_problem)
  std::vector<Method> methods = {{"MNI", "mni"}, {"NRI", "nri"}};
};

struct PandaCloverResults {
  PandaCloverOptions options;
  // [level][method][noise]; noise 0 is zero, 1 the ramp ω(t_k) = t_k/T.
  std::vector<std::vector<std::vector<TrackingRun>>> runs;
  std::string ramp;  // the ramp's spec, linear:1/T,0
  PathMeasures path;
  double path_scale = 0.0;  // the clover's a
  int rows = 0;
  Eigen::VectorXd lower, upper;  // the joint limits
  const TrackingRun& run(Level level, const std::string& method, bool ramp) const;
};

inline const char* const kPandaNoiseKeys[] = {"zero", "ramp"};

// Throws std::invalid_argument when the methods lack MNI or NRI.
// `progress` is told after each run.
PandaCloverResults compute_panda_clover(const Plugins& plugins,
                                        const PandaCloverOptions& options = {},
                                        const Progress& progress = {});
std::vector<Claim> assess_panda_clover(const PandaCloverResults& results);
report::Report render_panda_clover(const PandaCloverResults& results,
                                   const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments
