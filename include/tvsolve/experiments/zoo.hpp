// The field's problem zoo as one comparison (issue 20, docs/zoo.md): NRI, ZNN, ZDT, MNI, NSN
// and the `ceres` baseline on every zoo problem at Δ = 0.01 and 0.001 under zero, constant,
// linear and random noise, with a zero-noise Δ ladder for each rule's order.
//
//   compute_zoo  options → every cell's run and the ladder's, in memory (no I/O)
//   assess_zoo   results → the theory's claims (docs/theory.md), each with our numbers
//   render_zoo   results and claims → the report; its prose is written from its CSV
//
// bratu-classic is the zoo's fold: its λ ramp is set to the run's tf, and its rows report the
// t and λ where each rule stopped with `fold` rather than an MSSRE past it.
#pragma once

#include "tvsolve/experiments/baseline.hpp"
#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/method.hpp"
#include "tvsolve/experiments/progress.hpp"

#include "tvsolve/report/report.hpp"
#include "tvsolve/simulate.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments {

// A zoo problem at the size the comparison runs it.
struct ZooProblem {
  std::string key;      // the report's name for it: "matrix-inverse-zhang"
  std::string problem;  // the registry's name
  Config settings;      // its settings (bratu-classic's ramp is the run's tf, set by compute)
  std::string size;     // "2×2 rotation", for the report
  bool linear = true;   // f linear in x: where docs/theory.md's orders and offsets are derived
};

struct ZooNoise {
  std::string key;    // "zero", "constant", "linear", "random"
  std::string label;  // "constant ω = 10"
  std::string spec;   // the disturbance spec
};

// The key of the fold problem, whose rows report where each rule stopped.
inline const char* const kZooFoldProblem = "bratu-classic";

// The zoo at the sizes of the committed report (docs/results/zoo.md).
std::vector<ZooProblem> zoo_problems();
// NRI, ZNN, ZDT, MNI, NSN, then the Ceres row where the `ceres` stepper is built in.
std::vector<Method> zoo_methods();

struct ZooOptions : ReproductionOptions {
  std::vector<ZooProblem> problems = zoo_problems();
  std::vector<Method> methods = zoo_methods();
  double gain = 0.25;           // ϑ = η (MNI, ZNN, ZDT)
  double a1 = 0.7, a2 = 0.3;    // NSN's gains
  double tf = 5.0;              // t ∈ [0, tf)
  std::vector<double> dts = {0.01, 0.001};
  // More zero-noise Δ: each order is fitted over these and the two above (empty: the two Δ
  // alone). The conventions' variants leave them out, as injection does not change them.
  std::vector<double> ladder = {0.02, 0.005, 0.0025};
  std::vector<ZooNoise> noises = {
      {"zero", "zero ω = 0", "zero"},
      {"constant", "constant ω = 10", "constant:10"},
      {"linear", "linear ω = 10(t + 1)", "linear:10,10"},
      {"random", "random ω ∈ [−1, 1] + 10", "uniform:10,1"},
  };
  // The MSSRE window: the second half of the run.
  Window window() const { return Window{0.5 * tf, tf}; }
};

struct ZooCell {
  Summary summary;
  std::vector<Sample> trace;
  double end_t = 0.0;  // t of the last sample measured (the fold's, where the run stopped there)
  double end_lambda = 0.0;  // bratu-classic: λ there; NaN for the other problems
};

struct ZooResults {
  ZooOptions options;
  std::vector<std::vector<std::vector<std::vector<ZooCell>>>> cells;  // [problem][dt][method][noise]
  std::vector<std::vector<std::vector<ZooCell>>> ladder;  // [problem][method][ladder Δ], zero noise
  std::vector<long> unknowns;                             // [problem]

  const ZooCell& cell(const std::string& problem, std::size_t dt, const std::string& label,
                      const std::string& noise) const;
  std::size_t problem_index(const std::string& key) const;  // throws std::invalid_argument
};

// Keeps the problems named in `keys` (comma-separated, the report's names), in the zoo's order;
// throws std::invalid_argument naming a key there is no such problem for.
std::vector<ZooProblem> select_zoo_problems(const std::string& keys);

// Throws std::invalid_argument on options the assessment cannot read (two Δ; the rows NRI,
// ZNN, ZDT, MNI, NSN; the four noise keys). `progress` is told after each run.
ZooResults compute_zoo(const Plugins& plugins, const ZooOptions& options = {},
                       const Progress& progress = {});
std::vector<Claim> assess_zoo(const ZooResults& results);
report::Report render_zoo(const ZooResults& results, const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments
