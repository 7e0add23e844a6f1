// Measured properties of the steppers: sweeps of one parameter (the sampling
// period Δ, or the magnitude of a disturbance), each run to steady state, and
// the least-squares slope of log MSSRE against the log of that parameter —
// the convergence order for a Δ sweep, the noise sensitivity for a magnitude
// sweep (0: independent of the magnitude, 1: in proportion to it).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/simulate.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace tvsolve {

// `count` values first, first·ratio, first·ratio², …; throws std::invalid_argument
// unless first > 0, ratio > 0, ratio ≠ 1 and count >= 2.
std::vector<double> geometric_ladder(double first, double ratio, int count);

// log10 y ≈ intercept + slope · log10 x over the points with finite x, y > 0.
struct LogLogFit {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double residual = std::numeric_limits<double>::quiet_NaN();  // RMS of the log10 residuals
  int points = 0;  // fewer than 2: no fit, NaN
};
LogLogFit fit_log_log(const std::vector<double>& x, const std::vector<double>& y);

// One run of a registered stepper from the problem's default initial state.
struct StudyCase {
  std::string stepper = "mni";
  Config gains;                     // the stepper's settings
  std::string backend = "cod";
  Config backend_settings;
  std::vector<std::string> noise;   // disturbance specs, summed (none: zero)
  std::uint64_t seed = 1;           // of the random noise
  SimulateOptions options;          // Δ, horizon, MSSRE window, injection
};
Summary run_steady_state(const Plugins& plugins, const Problem& problem, const StudyCase& study);

struct StudyPoint {
  double parameter = 0.0;  // Δ, or the noise magnitude
  Summary summary;
};

// One run per Δ; the MSSRE window stays the same interval of time for every Δ.
std::vector<StudyPoint> sweep_sampling_period(const Plugins& plugins, const Problem& problem, const StudyCase& study,
                                              const std::vector<double>& dts);
// One run per magnitude, the noise `noise_template` with every "{}" replaced by
// it (e.g. "constant:{}", "linear:{},0", "uniform:0,{}"), added to study.noise.
// Throws std::invalid_argument when the template has no "{}".
std::vector<StudyPoint> sweep_noise_magnitude(const Plugins& plugins, const Problem& problem, const StudyCase& study,
                                              const std::string& noise_template,
                                              const std::vector<double>& magnitudes);
// The template with every "{}" replaced by `magnitude`.
std::string instantiate_noise(const std::string& noise_template, double magnitude);

// The fit over the points whose run completed.
LogLogFit fit_points(const std::vector<StudyPoint>& points);

}  // namespace tvsolve
