#include "tvsolve/experiments/tracking.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/problems/joint_chain.hpp"
#include "tvsolve/problems/pose_tracking.hpp"
#include "tvsolve/problems/serial_chain.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/problems/velocity_tracking.hpp"
#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve::experiments {

const char* to_string(Level level) {
  return level == Level::Position ? "position level" : "velocity level";
}
const char* key_of(Level level) { return level == Level::Position ? "position" : "velocity"; }

namespace {

constexpr long kMaxRows = 1000;

// Records the trajectory (TrajectoryColumns) and watches the joint limits.
class TrajectoryRecorder final : public Observer {
 public:
  TrajectoryRecorder(const Problem& problem, const Path& path, TrackingRun& run)
      : problem_(problem), path_(path), run_(run) {
    if (arm_limits(problem, lower_, upper_))
      run_.limit_margin = std::numeric_limits<double>::infinity();
    prepare_evaluation(problem_, eval_);
  }

  void on_start(const Problem&, const SimulateOptions& options) override {
    dt_ = options.dt;
    stride_ = std::max(1L, options.sample_count() / kMaxRows);
    auto& columns = run_.trajectory.columns;
    columns = {"k", "t", "error"};
    const int n = problem_.cols();
    for (int j = 1; j <= n; ++j) columns.push_back("x_" + std::to_string(j));
    for (int j = 1; j <= n; ++j) columns.push_back("xdot_" + std::to_string(j));
    for (const char* c : {"p_x", "p_y", "p_z", "r_x", "r_y", "r_z"}) columns.push_back(c);
  }

  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override {
    watch_limits(sample.t, x_k);
    // ẋ_k against the previous sample (not the previous row), so it is the rate at t_k.
    if (sample.k == 0 || previous_.size() != x_k.size())
      rate_.setZero(x_k.size());
    else
      rate_ = (x_k - previous_) / dt_;
    if (rate_.allFinite()) run_.peak_rate = std::max(run_.peak_rate, rate_.cwiseAbs().maxCoeff());
    block_error_ = std::max(block_error_, sample.residual);
    if (sample.k % stride_ == 0) add_row(sample, x_k);
    last_ = sample;
    previous_ = x_k;
    pending_ = sample.k % stride_ != 0;
  }

  void on_finish(const Summary&) override {
    if (pending_) add_row(last_, previous_);  // the last sample computed is always shown
  }

 private:
  void watch_limits(double t, const Eigen::VectorXd& x) {
    for (Eigen::Index j = 0; j < lower_.size(); ++j) {
      const double margin = std::min(x[j] - lower_[j], upper_[j] - x[j]);
      if (margin < run_.limit_margin) {
        run_.limit_margin = margin;
        run_.limit_joint = static_cast<int>(j);
        run_.limit_time = t;
      }
    }
  }

  void add_row(const Sample& sample, const Eigen::VectorXd& x) {
    problem_.evaluate(x, sample.t, EvalRequest{}, eval_);
    const Eigen::Vector3d desired = path_.position(sample.t);
    const Eigen::Vector3d actual = eval_.f + desired;  // f = p(x) − r_d(t)
    run_.final_offset = eval_.f;                       // the last row added is the last sample
    std::vector<double> row{static_cast<double>(sample.k), sample.t, block_error_};
    for (Eigen::Index j = 0; j < x.size(); ++j) row.push_back(x[j]);
    for (Eigen::Index j = 0; j < x.size(); ++j) row.push_back(rate_[j]);
    for (int a = 0; a < 3; ++a) row.push_back(actual[a]);
    for (int a = 0; a < 3; ++a) row.push_back(desired[a]);
    run_.trajectory.add_row(std::move(row));
    block_error_ = 0.0;
  }

  const Problem& problem_;
  const Path& path_;
  TrackingRun& run_;
  Evaluation eval_;
  Eigen::VectorXd lower_, upper_, previous_, rate_;
  double dt_ = 0.0;
  long stride_ = 1;
  double block_error_ = 0.0;
  Sample last_{0, 0.0, 0.0};
  bool pending_ = false;
};

}  // namespace

TrackingRun run_tracking_case(const Plugins& plugins, const Problem& problem, const Path& path,
                              const TrackingCase& c, const ReproductionOptions& options) {
  const auto stepper = make_stepper(plugins, c.method, c.gains, options);
  const auto disturbance = plugins.disturbance(c.noise, options.seed);
  SimulateOptions simulate_options;
  simulate_options.t0 = 0.0;
  simulate_options.tf = c.tf;
  simulate_options.dt = c.dt;
  simulate_options.injection = c.injection;
  simulate_options.window_set = true;
  simulate_options.window = Window{0.0, c.tf};
  simulate_options.divergence_threshold = 1e6;  // metres: far past any reachable position

  TrackingRun run;
  TrajectoryRecorder recorder(problem, path, run);
  const Eigen::VectorXd x0 = problem.default_initial_state();
  Result result;
  if (c.level == Level::Velocity) {
    Eigen::VectorXd lower, upper;
    if (!arm_limits(problem, lower, upper))
      throw std::invalid_argument(problem.name() + ": the velocity level needs a serial arm");
    VelocityLevel formulation(problem);
    result = simulate(formulation, *stepper, *disturbance, x0, simulate_options, {&recorder});
  } else {
    result = simulate(problem, *stepper, *disturbance, x0, simulate_options, {&recorder});
  }
  run.summary = result.summary;
  run.trace = std::move(result.trace);
  return run;
}

double max_error(const TrackingRun& run, double t_begin, double t_end) {
  if (run.summary.status != RunStatus::Completed) return std::numeric_limits<double>::quiet_NaN();
  return mssre(run.trace, Window{t_begin, t_end});
}

std::string error_text(const TrackingRun& run, double t_begin, double t_end) {
  if (run.summary.status == RunStatus::Completed)
    return report::sci(max_error(run, t_begin, t_end)) + " m";
  TextStream text;
  text << "stopped at t = " << (run.trace.empty() ? 0.0 : run.trace.back().t) << " ("
       << to_string(run.summary.status) << ")";
  return text.str();
}

double total_update_seconds(const Summary& summary) {
  return summary.actpu * static_cast<double>(summary.steps);
}

double worst(const std::vector<double>& values) {
  double w = 0.0;
  for (double v : values)
    w = std::isnan(v) ? std::numeric_limits<double>::infinity() : std::max(w, v);
  return w;
}

std::string limits_text(const std::vector<std::pair<std::string, const TrackingRun*>>& runs) {
  TextStream inside, outside;
  inside.precision(3);
  outside.precision(3);
  int n_inside = 0, n_outside = 0;
  const TrackingRun* tightest = nullptr;
  std::string tightest_label;
  for (const auto& [label, run] : runs) {
    if (run->limit_margin >= 0.0) {
      ++n_inside;
      if (!tightest || run->limit_margin < tightest->limit_margin) {
        tightest = run;
        tightest_label = label;
      }
    } else {
      outside << (n_outside++ ? "; " : "") << label << " (joint " << run->limit_joint + 1
              << " by up to " << -run->limit_margin << " rad, at t = " << run->limit_time << " s)";
    }
  }
  TextStream text;
  text.precision(3);
  text << "**Joint limits.** " << n_inside << " of " << runs.size() << " runs stay inside";
  if (tightest)
    text << " (closest: " << tightest_label << ", joint " << tightest->limit_joint + 1 << " "
         << tightest->limit_margin << " rad from its limit at t = " << tightest->limit_time
         << " s)";
  if (n_outside)
    text << "; these leave them (no rule enforces limits; angles are not wrapped, so a joint "
            "that spins counts every turn): "
         << outside.str();
  text << ".";
  return text.str();
}

PathMeasures measure_path(const Path& path, double dt, double duration) {
  PathMeasures m;
  Eigen::Vector3d lo = path.position(duration), hi = lo;
  const double h = 1e-5;  // central differences of ṙ_d
  for (long k = 0; k < static_cast<long>(duration / dt); ++k) {
    const double t = k * dt;
    m.peak_speed = std::max(m.peak_speed, path.velocity(t).norm());
    m.peak_acceleration = std::max(
        m.peak_acceleration, ((path.velocity(t + h) - path.velocity(t - h)) / (2 * h)).norm());
    lo = lo.cwiseMin(path.position(t));
    hi = hi.cwiseMax(path.position(t));
  }
  m.extent = hi - lo;
  return m;
}

double reach_bound(const SerialChain& chain) {
  double reach = chain.tool().translation().norm();
  for (const DHJoint& j : chain.joints()) reach += std::hypot(j.a, j.d);
  return reach;
}

double reach_bound(const JointChain& chain) {
  double reach = chain.tool().translation().norm();
  for (const ChainJoint& j : chain.joints()) reach += j.origin.translation().norm();
  return reach;
}

std::string urdf_note(const std::string& urdf) {
  if (urdf.empty()) return "";
  return " The arm is read from `" + urdf +
         "` (problem `urdf-tracking`, task = position) instead of its DH plugin: the same task "
         "from the same joint values (docs/robots.md, \"Reproductions through URDF\").";
}

bool arm_limits(const Problem& problem, Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  if (auto* dh = dynamic_cast<const PositionTrackingProblem*>(&problem)) {
    lower = dh->chain().lower_limits();
    upper = dh->chain().upper_limits();
    return true;
  }
  if (auto* urdf = dynamic_cast<const ChainTrackingProblem*>(&problem);
      urdf != nullptr && urdf->task() == TrackingTask::Position) {
    lower = urdf->chain().lower_limits();
    upper = urdf->chain().upper_limits();
    return true;
  }
  return false;
}

double arm_reach(const Problem& problem) {
  if (auto* dh = dynamic_cast<const PositionTrackingProblem*>(&problem))
    return reach_bound(dh->chain());
  if (auto* urdf = dynamic_cast<const ChainTrackingProblem*>(&problem))
    return reach_bound(urdf->chain());
  throw std::invalid_argument(problem.name() + ": not a serial arm's problem");
}

std::unique_ptr<Problem> arm_problem(const Plugins& plugins, const std::string& name,
                                     const std::string& curve, double duration,
                                     const std::string& urdf) {
  auto dh = plugins.problem(name, Config().set("T", duration));
  if (urdf.empty()) return dh;
  const auto* path = dynamic_cast<const CurvePath*>(dh->tracked_path());
  if (path == nullptr) throw std::logic_error(name + ": its path is not a curve");
  if (!plugins.problems.contains("urdf-tracking"))
    throw std::invalid_argument(name + ": urdf is set, but this build has no URDF support "
                                "(liburdfdom-dev was not found)");
  const Eigen::VectorXd home = dh->default_initial_state();
  TextStream list;
  list.precision(17);
  for (Eigen::Index i = 0; i < home.size(); ++i) list << (i ? "," : "") << home[i];
  const Timing& timing = path->timing();
  Config settings;
  settings.set("urdf", urdf)
      .set("task", "position")
      .set("path", curve)
      .set("T", timing.duration)
      .set("scale", path->placement().scale)
      .set("phi_max", timing.phi_max)
      .set("timing", timing.profile == Timing::Profile::Smooth ? "smooth" : "linear")
      .set("home", list.str());
  return plugins.problem("urdf-tracking", settings);
}

}  // namespace tvsolve::experiments
