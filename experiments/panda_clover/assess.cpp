// The Panda's claims (seed 000 Section V-B, Fig. 11), decided on the maximum
// position error over t ∈ [0, T) and the pen's height at the end.
#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {

std::vector<Claim> assess_panda_clover(const PandaCloverResults& r) {
  const PandaCloverOptions& o = r.options;
  const double T = o.duration;
  auto whole = [&](Level level, const char* rule, bool ramp) {
    return max_error(r.run(level, rule, ramp), 0.0, T);
  };
  TextStream span;
  span << "t ∈ [0, " << T << ")";
  std::vector<Claim> out;

  Claim tiny;
  tiny.key = "mni-tiny-error";
  tiny.paper = "Under ω = kΔ/T, MNI draws the clover with a tiny position error (Fig. 11a)";
  tiny.ours = "max error over " + span.str() + ": position level " +
              error_text(r.run(Level::Position, "MNI", true), 0, T) + ", velocity level " +
              error_text(r.run(Level::Velocity, "MNI", true), 0, T) +
              " (zero noise: " + error_text(r.run(Level::Position, "MNI", false), 0, T) + " and " +
              error_text(r.run(Level::Velocity, "MNI", false), 0, T) + ")";
  bool tolerated = true;
  double nri_over_mni = 1e300;  // how much larger NRI's error is, in the form where it is least
  double worst_ratio = 0.0;
  for (Level level : {Level::Position, Level::Velocity}) {
    const double ratio = whole(level, "MNI", true) / whole(level, "MNI", false);
    worst_ratio = std::max(worst_ratio, ratio);
    tolerated = tolerated && ratio <= o.tolerated;
    nri_over_mni = std::min(nri_over_mni, whole(level, "NRI", true) / whole(level, "MNI", true));
  }
  tiny.numbers = {{"noise_over_noise_free", worst_ratio}};
  tiny.verdict = tolerated ? Verdict::Confirmed : Verdict::NotConfirmed;
  tiny.why = tolerated ? "the noise adds next to nothing to MNI's noise-free error; at velocity "
                         "level that error is the O(Δ) drift of integrating the joints"
                       : "the noise raises MNI's error by more than " +
                             std::to_string(static_cast<int>(100 * (o.tolerated - 1))) + " %";
  out.push_back(tiny);

  Claim nri;
  nri.key = "nri-presses";
  nri.paper =
      "NRI's position error is too large: the pen presses on the desk, the robot's "
      "reflex aborts the motion (Fig. 11b)";
  const double z_pos = r.run(Level::Position, "NRI", true).final_offset.z();
  const double z_vel = r.run(Level::Velocity, "NRI", true).final_offset.z();
  TextStream ours;
  ours << std::setprecision(3) << "max error: position level "
       << error_text(r.run(Level::Position, "NRI", true), 0, T) << ", velocity level "
       << error_text(r.run(Level::Velocity, "NRI", true), 0, T) << "; the pen ends " << -1e3 * z_pos
       << " mm (position level) and " << -1e3 * z_vel << " mm (velocity level) below the desk's "
       << "surface";
  nri.ours = ours.str();
  const bool pressed = z_pos < 0 && z_vel < 0;
  nri.numbers = {{"nri_over_mni", nri_over_mni}, {"z_position", z_pos}, {"z_velocity", z_vel}};
  nri.verdict = nri_over_mni > o.pressed && pressed ? Verdict::Partly : Verdict::NotConfirmed;
  nri.why = "the error is at least " + report::sci(nri_over_mni, 2) +
            " times MNI's in the same form" + (pressed ? " and drives the pen into the desk" : "") +
            "; a simulation has no contact force and no reflex to abort";
  out.push_back(nri);
  return out;
}

}  // namespace tvsolve::experiments
