// What the tracking reproductions (puma560, panda-clover, serial-butterfly,
// stewart) share: running one case at position or velocity level with its
// trajectory recorded in memory for the figures, and the measures and
// sentences their assessments and reports are made of.
#pragma once

#include "tvsolve/experiments/method.hpp"
#include "tvsolve/experiments/progress.hpp"

#include "tvsolve/problem.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/report/figure.hpp"
#include "tvsolve/simulate.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tvsolve {
class SerialChain;
class JointChain;
}

namespace tvsolve::experiments {

// Position level: the stepper solves f(x, t) = p(x) − r_d(t) = 0 (tracking.hpp,
// stewart.hpp). Velocity level: seed 000 eq. (29)–(30), J(θ_k) θ̇ = ṙ_d(t_k),
// joints integrated (velocity_tracking.hpp; serial arms only).
enum class Level { Position, Velocity };
// "position level", "velocity level".
const char* to_string(Level level);
// "position", "velocity": for file names and CSV columns.
const char* key_of(Level level);

struct TrackingCase {
  Method method;
  Config gains;  // the experiment's gains (theta, eta, a1, a2); the method takes those it declares
  std::string noise = "zero";
  double dt = 0.01;
  double tf = 5.0;
  Level level = Level::Position;
  NoiseInjection injection = NoiseInjection::ScaledBySamplingPeriod;
};

// The trajectory's columns (1-based, for gnuplot), for n unknowns:
// k, t, error, x_1…x_n, ẋ_1…ẋ_n, p_x, p_y, p_z, r_x, r_y, r_z. ẋ_k is
// (x_k − x_{k−1})/Δ (0 at k = 0). At most about 1000 rows are kept: each row
// is one sample, and its error is the largest of the samples since the
// previous row, so that no spike is lost.
struct TrajectoryColumns {
  int n;
  int error() const { return 3; }
  int angle(int j) const { return 4 + j; }
  int velocity(int j) const { return 4 + n + j; }
  int actual(int axis) const { return 4 + 2 * n + axis; }
  int desired(int axis) const { return 7 + 2 * n + axis; }
};

struct TrackingRun {
  Summary summary;
  std::vector<Sample> trace;     // residual = the position error ‖p(x_k) − r_d(t_k)‖
  report::DataTable trajectory;  // TrajectoryColumns, for the figures
  // Serial arms: the smallest distance of any joint to its nearest limit over
  // the run (rad; negative: outside by that much), and that joint (0-based).
  double limit_margin = 0.0;
  int limit_joint = -1;
  double limit_time = 0.0;
  double peak_rate = 0.0;  // the largest |ẋ_j| over the run (joint or leg speed)
  Eigen::Vector3d final_offset = Eigen::Vector3d::Zero();  // p(x) − r_d(t) at the last sample
};

// Runs `c` on `problem` (an arm's PositionTrackingProblem, a URDF chain's
// ChainTrackingProblem at task = position, or the platform's problem at position level), whose desired path is `path`, from its default
// initial state, with a stepper of its own. Throws std::invalid_argument on a
// bad case (unknown stepper, velocity level for a problem that is no arm).
TrackingRun run_tracking_case(const Plugins& plugins, const Problem& problem, const Path& path,
                              const TrackingCase& c, const ReproductionOptions& options);

// The largest position error over [t_begin, t_end), NaN where the run stopped before.
double max_error(const TrackingRun& run, double t_begin, double t_end);
// "1.23e-03 m", or "stopped at t = 0.42 (diverged)" for a run that did not complete.
std::string error_text(const TrackingRun& run, double t_begin, double t_end);
// Total computing time: Σ of the update times (ACTPU × updates), in seconds.
double total_update_seconds(const Summary& summary);
// The largest of the values, NaN (a stopped run) counting as infinite.
double worst(const std::vector<double>& values);

// One sentence on the joint limits over labelled runs of a serial arm: the
// smallest margin of those that stay inside, and each run that leaves them.
std::string limits_text(const std::vector<std::pair<std::string, const TrackingRun*>>& runs);

// Measures of a desired path over the samples t_k = kΔ < T.
struct PathMeasures {
  double peak_speed = 0.0;         // max |ṙ_d|, m/s
  double peak_acceleration = 0.0;  // max |r̈_d|, m/s², by central differences of ṙ_d
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  // max − min of r_d per axis, m
};
PathMeasures measure_path(const Path& path, double dt, double duration);
// An upper bound of a serial arm's reach: the lengths of its links, Σ √(a² + d²), and its tool;
// of a URDF chain, the lengths of its joints' origins and its tool (the same sum for a URDF
// written from the DH table, as models/ are).
double reach_bound(const SerialChain& chain);
double reach_bound(const JointChain& chain);

// For a report: "" when `urdf` is empty; else a sentence saying the arm was read from that file.
std::string urdf_note(const std::string& urdf);

// The joint limits of a serial arm's problem (a PositionTrackingProblem or a
// ChainTrackingProblem) into lower and upper; false for any other problem.
bool arm_limits(const Problem& problem, Eigen::VectorXd& lower, Eigen::VectorXd& upper);
// The reach_bound of an arm's problem; throws std::invalid_argument for another.
double arm_reach(const Problem& problem);

// The problem of an arm's reproduction: the DH plugin `name` with T = duration
// when `urdf` is empty; otherwise the same task through `urdf-tracking` on that
// file (task = position): the same curve `curve`, scale, timing and starting
// joint values as the plugin's, its path placed at the URDF tip's position
// there. Throws std::invalid_argument (one line) when the URDF layer is not
// built in or the file is refused.
std::unique_ptr<Problem> arm_problem(const Plugins& plugins, const std::string& name,
                                     const std::string& curve, double duration,
                                     const std::string& urdf);

}  // namespace tvsolve::experiments
