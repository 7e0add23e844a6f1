// Seed 000 Section V-A, Figs. 7–10 and Table II: PUMA 560 tracks the tricuspid
// path (T = 5 s, Δ = 0.01, ϑ = η = 0.25) with MNI, ZNN and NRI under four
// noises, at position level and at the seed's velocity level (30); and the
// noise at which each form's MNI keeps the error below the seed's 3 mm.
// A row labelled Ceres (the `ceres` stepper, in the defaults where it is built
// in) is the solve-to-convergence baseline: the assessment adds its claims
// (Claim::source kBaselineSource) and the report a section of its own.
//
//   compute_puma560  options → every run and the sweep, in memory
//   assess_puma560   results → the paper's claims with our numbers and verdicts
//   render_puma560   results and claims → the report
#pragma once

#include "tvsolve/experiments/baseline.hpp"
#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/progress.hpp"
#include "tvsolve/experiments/tracking.hpp"

#include "tvsolve/report/report.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments {

// A noise of the seed, scalable for the sweep: KIND:a·s[,b·s].
struct PumaNoise {
  std::string key;    // "zero", "constant", "linear", "random": the assessment finds them by it
  std::string label;  // as the seed writes it
  std::string kind;   // the disturbance model: zero, constant, linear, uniform
  double a = 0.0, b = -1.0;  // its values; b < 0: a one-parameter model
  std::string figure;
  std::string spec(double scale = 1.0) const;
};

struct Puma560Options : ReproductionOptions {
  double dt = 0.01;
  double duration = 5.0;  // T
  double gain = 0.25;     // ϑ = η
  double bound = 3.0e-3;  // m: the seed's bound on MNI's error under noise
  double settled = 1.0;   // s: errors after this leave out the start-up
  std::string urdf;       // empty: the DH plugin; a file: the same task through it (arm_problem)
  std::vector<Method> methods = seed000_methods();  // MNI, ZNN, NRI (and Ceres)
  std::vector<PumaNoise> noises = {
      {"zero", "zero ω = 0", "zero", 0.0, -1.0, "Fig. 7"},
      {"constant", "constant ω = 200", "constant", 200.0, -1.0, "Fig. 8"},
      {"linear", "linear ω = 200(t + 1)", "linear", 200.0, 200.0, "Fig. 9"},
      {"random", "random ω ∈ 2·[−1, 1] + 200", "uniform", 200.0, 2.0, "Fig. 10"},
  };
  // The sweep: the noisy noises scaled by s, MNI only.
  std::vector<double> scales = {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2,
                                2e-2, 5e-2, 0.1,  0.2,  0.5,  1.0};
  // Seed 000 Table II: total computing time (s) [method][noise] of the seed's MNI, ZNN, NRI.
  std::vector<std::vector<double>> paper_seconds = {
      {3.168, 3.203, 3.272, 3.451}, {3.119, 8.733, 11.028, 9.286}, {2.623, 3.108, 3.065, 2.989}};
};

struct Puma560Results {
  Puma560Options options;
  std::vector<std::vector<std::vector<TrackingRun>>> runs;  // [level][method][noise]
  // MNI's max error over [0, T) [level][noisy noise][scale], and ω* where it crosses the bound.
  std::vector<std::vector<std::vector<double>>> sweep;
  std::vector<std::vector<double>> omega_star;  // NaN: even the smallest fails; +inf: none does
  PathMeasures path;
  double path_scale = 0.0;  // the tricuspid's c
  double reach = 0.0;       // reach_bound of the arm
  int rows = 0, joints = 0;

  const TrackingRun& run(Level level, const std::string& method, const std::string& noise) const;
  // The seed's Table II time of a method labelled MNI, ZNN or NRI; NaN for another.
  double paper_seconds(const std::string& method, const std::string& noise) const;
};

// The levels every case runs at.
inline const Level kPumaLevels[] = {Level::Position, Level::Velocity};

// One run: `method` under `noise` scaled by `scale`, at `level`.
TrackingRun run_puma560_case(const Plugins& plugins, const Problem& problem,
                             const Puma560Options& options, const Method& method,
                             const PumaNoise& noise, Level level, double scale = 1.0);

// Throws std::invalid_argument when the methods lack MNI, ZNN or NRI or the noises a key.
// `progress` is told after each run.
Puma560Results compute_puma560(const Plugins& plugins, const Puma560Options& options = {},
                               const Progress& progress = {});
std::vector<Claim> assess_puma560(const Puma560Results& results);
report::Report render_puma560(const Puma560Results& results, const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments
