// A study's finding: per stepper, the least-squares slope of log MSSRE against
// the log of the swept parameter, and the slopes between neighbouring points,
// which stay constant where the power law holds and drift where it stops.
#include "tvsolve/experiments/study.hpp"

#include <algorithm>
#include <cmath>

namespace tvsolve::experiments {

std::vector<SlopeFinding> assess_study(const StudyResults& results) {
  std::vector<SlopeFinding> out;
  for (const StudySeries& s : results.series) {
    SlopeFinding f;
    f.stepper = s.stepper;
    f.label = s.label;
    f.fit = fit_log_log(s.parameter, s.mssre);
    f.local_min = f.local_max = NAN;
    for (std::size_t i = 0; i + 1 < s.parameter.size(); ++i) {
      const double y0 = s.mssre[i], y1 = s.mssre[i + 1];
      if (!(y0 > 0 && y1 > 0)) continue;
      const double slope = std::log(y1 / y0) / std::log(s.parameter[i + 1] / s.parameter[i]);
      f.local_min = std::isnan(f.local_min) ? slope : std::min(f.local_min, slope);
      f.local_max = std::isnan(f.local_max) ? slope : std::max(f.local_max, slope);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace tvsolve::experiments
