// Seed 001 Figs. 1–2: the 5-joint redundant arm tracks the butterfly (27) for
// 10 s at l = 0.001 under the constant bias Ξ = 2, with DTNSNS against NRIS,
// ZDES and ZDTS (its Table I), at position level; the raw injection of Ξ as a
// diagnostic.
//
//   compute_serial_butterfly → assess_serial_butterfly → render_serial_butterfly.
#pragma once

#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/tracking.hpp"

#include "tvsolve/report/report.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments {

struct SerialButterflyOptions : ReproductionOptions {
  double dt = 0.001;           // l
  double duration = 10.0;      // T
  double bias = 2.0;           // Ξ
  double settled = 1.0;        // s: the steady state starts here
  double a1 = 1.0, a2 = 0.25;  // DTNSN's gains; ZDE's and ZDT's gain is a2 (seed 001 Table I)
  std::vector<Method> methods = {
      {"DTNSNS", "nsn"}, {"NRIS", "nri"}, {"ZDES", "znn"}, {"ZDTS", "zdt"}};
};

// The conditions every method runs under: no noise, the bias injected as l·Ξ, and raw.
struct ButterflyCondition {
  const char* key;
  const char* label;
  bool biased;
  NoiseInjection injection;
};
inline const ButterflyCondition kButterflyConditions[] = {
    {"zero", "zero noise", false, NoiseInjection::ScaledBySamplingPeriod},
    {"bias", "injected l·Ξ", true, NoiseInjection::ScaledBySamplingPeriod},
    {"bias-raw", "injected raw", true, NoiseInjection::Raw},
};

struct SerialButterflyResults {
  SerialButterflyOptions options;
  std::vector<std::vector<TrackingRun>> runs;  // [condition][method]
  PathMeasures path;
  double path_scale = 0.0, phi_max = 0.0, reach = 0.0;
  Eigen::VectorXd home, lower, upper;
  int rows = 0;
  // Condition 0 zero, 1 bias, 2 bias-raw; the method by its label.
  const TrackingRun& run(int condition, const std::string& method) const;
};

// Throws std::invalid_argument when the methods lack DTNSNS, NRIS, ZDES or ZDTS.
// `progress` is told after each run.
SerialButterflyResults compute_serial_butterfly(const Plugins& plugins,
                                                const SerialButterflyOptions& options = {},
                                                const Progress& progress = {});
std::vector<Claim> assess_serial_butterfly(const SerialButterflyResults& results);
report::Report render_serial_butterfly(const SerialButterflyResults& results,
                                       const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments
