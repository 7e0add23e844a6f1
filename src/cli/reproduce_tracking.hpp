// What the tracking reproductions (puma560, panda-clover, serial-butterfly,
// stewart) share: their common options, running one case at position or
// velocity level with its trajectory recorded for the figures, and the pieces
// of their reports (claims with verdicts, cells, timings).
#pragma once

#include "tvsolve/report/files.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/simulate.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tvsolve::cli {

using namespace ::tvsolve::report;

struct ReproduceArgs {
  std::string out = "out/results";
  std::string backend = "cod";
  std::uint64_t seed = 1;  // of the random noise
  bool plots = true;
};
// Adds `reproduce NAME` with --out, --backend, --seed, --no-plots, running `run`.
void add_reproduction(CLI::App& reproduce, const std::string& name, const std::string& description,
                      void (*run)(const ReproduceArgs&));
// Throws std::runtime_error when plots are asked for and gnuplot is missing;
// creates OUT and OUT/DATA_DIR.
void prepare_output(const ReproduceArgs& args, const std::string& data_dir);

// Position level: the stepper solves f(x, t) = p(x) − r_d(t) = 0 (tracking.hpp,
// stewart.hpp). Velocity level: seed 000 eq. (29)–(30), J(θ_k) θ̇ = ṙ_d(t_k),
// joints integrated (velocity_tracking.hpp; serial arms only).
enum class Formulation { Position, Velocity };

// A rule as a seed names it ("DTNSNS") and as the registry does ("nsn").
struct NamedStepper {
  const char* label;
  const char* stepper;
};
const char* to_string(Formulation formulation);

struct TrackingCase {
  std::string stepper;  // registry name: nri, znn, zdt, mni, nsn
  Config gains;         // the stepper's settings: theta, eta, a1, a2
  std::string noise = "zero";
  double dt = 0.01;
  double tf = 5.0;
  Formulation formulation = Formulation::Position;
  NoiseInjection injection = NoiseInjection::ScaledBySamplingPeriod;
};

struct TrackingRun {
  Summary summary;
  std::vector<Sample> trace;  // residual = the position error ‖p(x_k) − r_d(t_k)‖
  std::string csv;            // the figure data; empty when not written
  // Serial arms: the smallest distance of any joint to its nearest limit over
  // the run (rad; negative: outside by that much), and that joint (0-based).
  double limit_margin = 0.0;
  int limit_joint = -1;
  double limit_time = 0.0;
  double peak_rate = 0.0;  // the largest |ẋ_j| over the run (joint or leg speed)
  Eigen::Vector3d final_offset = Eigen::Vector3d::Zero();  // p(x) − r_d(t) at the last sample
};

// The figure data's columns (1-based, for gnuplot), for n unknowns:
// k, t, error, x_1…x_n, ẋ_1…ẋ_n, p_x, p_y, p_z, r_x, r_y, r_z. ẋ_k is
// (x_k − x_{k−1})/Δ (0 at k = 0). At most about 1000 rows are written: each
// row is one sample, and its error is the largest of the samples since the
// previous row, so that no spike is lost.
struct TrajectoryColumns {
  int n;
  int error() const { return 3; }
  int angle(int j) const { return 4 + j; }
  int velocity(int j) const { return 4 + n + j; }
  int actual(int axis) const { return 4 + 2 * n + axis; }
  int desired(int axis) const { return 7 + 2 * n + axis; }
};

// Runs `c` on `problem` (an arm's PositionTrackingProblem, or the platform's
// problem at position level), whose desired path is `path`, from its default
// initial state. Writes the figure data to `csv` unless it is empty.
TrackingRun run_tracking_case(const Problem& problem, const Path& path, const TrackingCase& c,
                              const std::string& backend, std::uint64_t seed,
                              const std::string& csv);

// The largest position error over [t_begin, t_end), NaN where the run stopped before.
double max_error(const TrackingRun& run, double t_begin, double t_end);
// "1.23e-03 m", or "stopped at t = 0.42 (diverged)" for a run that did not complete.
std::string error_text(const TrackingRun& run, double t_begin, double t_end);
// Total computing time: Σ of the update times (ACTPU × updates), in seconds.
double total_update_seconds(const Summary& summary);

// One sentence on the joint limits over labelled runs of a serial arm: the
// smallest margin of those that stay inside, and each run that leaves them.
std::string limits_text(const std::vector<std::pair<std::string, const TrackingRun*>>& runs);

// A claim of a seed paper and what this run found.
enum class Verdict { Confirmed, Partly, NotConfirmed };
struct Claim {
  std::string paper;  // the claim, cited
  std::string ours;   // our numbers
  Verdict verdict;
  std::string why;  // the reason, when not confirmed
};
// "**Status:** 2 of 4 claims confirmed, 1 partly, 1 not confirmed."
std::string status_line(const std::vector<Claim>& claims);
// A Markdown table of the claims.
std::string claims_table(const std::vector<Claim>& claims);

}  // namespace tvsolve::cli
