// Seed 001 Figs. 3–5: the Gough–Stewart platform tracks the cylindrical path
// (28), v = 0.6 t, for 10 s with DTNSNP, NRIP, ZDEP and ZDTP under the constant
// bias 1 (l = 0.001), the linear noise t + 200 and the bounded random noise in
// [499.7, 500.3] (l = 0.01, 0.001, 0.0001); the raw injection as a diagnostic.
//
//   compute_stewart → assess_stewart → render_stewart, as table1.hpp.
#pragma once

#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/tracking.hpp"

#include "tvsolve/report/report.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments {

// One of the seed's three figures: a noise and its sampling gaps.
struct StewartExperiment {
  std::string key;           // "bias", "linear", "random": the assessment finds them by it
  std::string figure;        // the seed's figure
  std::string label;         // as the seed writes it
  std::string noise;         // the disturbance spec
  double offset = 0.0;       // the noise's constant part, for the magnitudes in the text
  double slope = 0.0;        // p of a ramp p·t + offset
  std::vector<double> gaps;  // l
};

struct StewartOptions : ReproductionOptions {
  double duration = 10.0;      // T
  double settled = 1.0;        // s: the steady state starts here
  double a1 = 1.0, a2 = 0.25;  // DTNSN's gains; ZDE's and ZDT's gain is a2 (seed 001 Table I)
  std::vector<Method> methods = {
      {"DTNSNP", "nsn"}, {"NRIP", "nri"}, {"ZDEP", "znn"}, {"ZDTP", "zdt"}};
  std::vector<StewartExperiment> experiments = {
      {"bias", "Fig. 3", "constant bias Ξ = 1", "constant:1", 1.0, 0.0, {0.001}},
      {"linear",
       "Fig. 4",
       "linear noise Ξ = t + 200",
       "linear:1,200",
       200.0,
       1.0,
       {0.01, 0.001, 0.0001}},
      {"random",
       "Fig. 5",
       "bounded random noise Ξ ∈ [499.7, 500.3]",
       "uniform:500,0.3",
       500.0,
       0.0,
       {0.01, 0.001, 0.0001}},
  };
};

inline const NoiseInjection kStewartInjections[] = {NoiseInjection::ScaledBySamplingPeriod,
                                                    NoiseInjection::Raw};
inline const char* const kStewartInjectionKeys[] = {"scaled", "raw"};

struct StewartResults {
  StewartOptions options;
  // [experiment][gap][injection][method]
  std::vector<std::vector<std::vector<std::vector<TrackingRun>>>> runs;
  double path_width = 0.0;              // m, the path's extent in x
  double leg = 0.0;                     // m, the legs' length at home
  double path_scale = 0.0, rate = 0.0;  // the drawing's scale; v = rate·t
  double base_radius = 0.0, platform_radius = 0.0, home_height = 0.0;
  int rows = 0, legs = 0;
  // The experiment by its key, the gap by its index, injection 0 scaled / 1 raw, the method by
  // label.
  const TrackingRun& run(const std::string& experiment, std::size_t gap, int injection,
                         const std::string& method) const;
  const StewartExperiment& experiment(const std::string& key) const;
};

// Throws std::invalid_argument when the methods lack DTNSNP, NRIP, ZDEP or
// ZDTP, or the experiments one of the keys.
// `progress` is told after each run.
StewartResults compute_stewart(const Plugins& plugins, const StewartOptions& options = {},
                               const Progress& progress = {});
std::vector<Claim> assess_stewart(const StewartResults& results);
report::Report render_stewart(const StewartResults& results, const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments
