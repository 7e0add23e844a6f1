// Seed 000 Table I and Figs. 3–6: MNI, ZNN and NRI on the 10×11 paper system
// (`paper-linear`) at Δ = 0.01 and 0.001 under four noise conditions.
//
//   compute_table1  options → every cell's run, in memory (no I/O)
//   assess_table1   results → the paper's claims, each with our numbers and a verdict
//   render_table1   results and claims → the report (Markdown, CSV, figures with their data)
//
// The rows are a list of methods, so that a stepper of the caller's (or a new
// plugin, one line in `methods`) takes a row; the assessment needs rows
// labelled MNI, ZNN and NRI, the paper's, and the four noises by their keys.
// A row labelled Ceres (the `ceres` stepper, in the defaults where it is built
// in) is the solve-to-convergence baseline: the assessment adds its claims
// (Claim::source kBaselineSource) and the report a section of its own.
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

// A noise condition of Table I.
struct Table1Noise {
  std::string key;     // "zero", "constant", "linear", "random": the assessment finds them by it
  std::string label;   // as the paper writes it
  std::string spec;    // the disturbance spec
  std::string figure;  // the paper's figure
  double level = 0.0;  // ω's constant part (200), for the closed-form offsets
  double slope = 0.0;  // λ of a linear noise λt + v
};

struct Table1Options : ReproductionOptions {
  int m = 10, n = 11;                       // the paper system's size (seed 000 Sec. IV)
  double gain = 0.25;                       // ϑ = η
  double tf = 10.0;                         // t ∈ [0, tf)
  std::vector<double> dts = {0.01, 0.001};  // the coarse Δ, then the fine one
  std::vector<Method> methods = seed000_methods();  // MNI, ZNN, NRI (and Ceres)
  std::vector<Table1Noise> noises = {
      {"zero", "zero ω = 0", "zero", "Fig. 3", 0.0, 0.0},
      {"constant", "constant ω = 200", "constant:200", "Fig. 4", 200.0, 0.0},
      {"linear", "linear ω = 200(t + 1)", "linear:200,200", "Fig. 5", 200.0, 200.0},
      {"random", "random ω ∈ 2·[−1, 1] + 200", "uniform:200,2", "Fig. 6", 200.0, 0.0},
  };
  // The paper states t in [0, 10) and a "steady state"; it gives no window. We
  // report the whole steady state and the part before P(t) nears singularity.
  Window steady_state{1.0, 10.0};
  Window well_conditioned{1.0, 4.0};
  bool znn_unit_gain = true;  // the diagnostic: the ZNN row again with η = 1
};

// Seed 000 Table I: MSSRE and ACTPU of the rule labelled `label` ("MNI",
// "ZNN", "NRI") at Δ = `dt` (0.01 or 0.001) under the noise `noise` (a key);
// NaN where the paper has no such cell.
double table1_paper_mssre(const std::string& label, double dt, const std::string& noise);
double table1_paper_actpu(const std::string& label, double dt, const std::string& noise);

struct Table1Cell {
  Summary summary;
  std::vector<Sample> trace;
  std::vector<Sample> solved;  // ‖f(x_{k+1}, t_k)‖ after each update (SolvedResidualMeter)
  double mssre(const Window& window) const { return tvsolve::mssre(trace, window); }
  // The largest ‖f(x_{k+1}, t_k)‖ over the updates at t_k in `window`: without
  // noise, how well the updates solved their own samples' equations.
  double solved_residual(const Window& window) const { return tvsolve::mssre(solved, window); }
};

struct Table1Results {
  Table1Options options;
  std::string problem;  // "paper-linear"
  int rows = 0, cols = 0;
  std::vector<std::vector<std::vector<Table1Cell>>> cells;  // [dt][method][noise]
  std::vector<std::vector<Table1Cell>> znn_unit_gain;       // [dt][noise]; empty when not asked
  // σ_min and σ_max of P(t) every 0.01 s over [0, tf): k, t, sigma_min, sigma_max.
  std::vector<double> sigma_t, sigma_min, sigma_max;

  // The cell at the dt-th Δ of the method labelled `label` under the noise keyed `noise`.
  const Table1Cell& cell(std::size_t dt, const std::string& label, const std::string& noise) const;
  // The ZNN diagnostic with η = 1 at the dt-th Δ under the noise keyed `noise`.
  const Table1Cell& znn_unit(std::size_t dt, const std::string& noise) const;
  // The median ACTPU of the method labelled `label` over all its cells: a
  // timing that one slow cell on a busy machine does not move.
  double median_actpu(const std::string& label) const;
  bool has_baseline() const { return has_method(options.methods, kBaselineLabel); }
  // The first status of a run that did not complete (Completed when all did).
  RunStatus first_failure() const;
};

// One cell: the method with ϑ = η = `gain` at Δ = dt under `noise`, from x₀ = 0.
Table1Cell run_table1_cell(const Plugins& plugins, const Problem& problem,
                           const Table1Options& options, const Method& method, double gain,
                           double dt, const Table1Noise& noise);

// Throws std::invalid_argument on options the assessment cannot read (two Δ,
// the methods MNI, ZNN, NRI and the four noise keys are required) or a bad plugin.
// `progress` is told after each run.
Table1Results compute_table1(const Plugins& plugins, const Table1Options& options = {},
                             const Progress& progress = {});
std::vector<Claim> assess_table1(const Table1Results& results);
report::Report render_table1(const Table1Results& results, const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments
