#include "reproduce_tracking.hpp"

#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/tracking.hpp"
#include "tvsolve/problems/velocity_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace tvsolve::cli {

void add_reproduction(CLI::App& reproduce, const std::string& name, const std::string& description,
                      void (*run)(const ReproduceArgs&)) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = reproduce.add_subcommand(name, description);
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--backend", args->backend, "pseudo-inverse backend")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the random noise")->capture_default_str();
  cmd->add_flag("!--no-plots", args->plots, "skip the gnuplot figures");
  cmd->callback([args, run] { run(*args); });
}

void prepare_output(const ReproduceArgs& args, const std::string& data_dir) {
  if (args.plots && !gnuplot_available())
    throw std::runtime_error(
        "gnuplot is not installed (apt-get install gnuplot-nox), or pass --no-plots");
  make_directories(args.out + "/" + data_dir);
}

const char* to_string(Formulation formulation) {
  return formulation == Formulation::Position ? "position level" : "velocity level";
}

namespace {

constexpr long kMaxRows = 1000;

// Writes the figure data (TrajectoryColumns) and watches the joint limits.
class TrajectoryRecorder final : public Observer {
 public:
  TrajectoryRecorder(const Problem& problem, const Path& path, std::string csv, TrackingRun& run)
      : problem_(problem), path_(path), csv_(std::move(csv)), run_(run) {
    if (auto* arm = dynamic_cast<const PositionTrackingProblem*>(&problem)) {
      lower_ = arm->chain().lower_limits();
      upper_ = arm->chain().upper_limits();
      run_.limit_margin = std::numeric_limits<double>::infinity();
    }
    prepare_evaluation(problem_, eval_);
  }

  void on_start(const Problem&, const SimulateOptions& options) override {
    dt_ = options.dt;
    stride_ = std::max(1L, options.sample_count() / kMaxRows);
    out_.precision(10);
    out_ << "k,t,error";
    const int n = problem_.cols();
    for (int j = 1; j <= n; ++j) out_ << ",x_" << j;
    for (int j = 1; j <= n; ++j) out_ << ",xdot_" << j;
    out_ << ",p_x,p_y,p_z,r_x,r_y,r_z\n";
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
    if (sample.k % stride_ == 0) write_row(sample, x_k);
    last_ = sample;
    previous_ = x_k;
    pending_ = sample.k % stride_ != 0;
  }

  void on_finish(const Summary&) override {
    if (pending_) write_row(last_, previous_);  // the last sample computed is always shown
    if (!csv_.empty()) write_file_atomically(csv_, out_.str());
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

  void write_row(const Sample& sample, const Eigen::VectorXd& x) {
    problem_.evaluate(x, sample.t, EvalRequest{}, eval_);
    const Eigen::Vector3d desired = path_.position(sample.t);
    const Eigen::Vector3d actual = eval_.f + desired;  // f = p(x) − r_d(t)
    run_.final_offset = eval_.f;                       // the last row written is the last sample
    out_ << sample.k << ',' << sample.t << ',' << block_error_;
    for (Eigen::Index j = 0; j < x.size(); ++j) out_ << ',' << x[j];
    for (Eigen::Index j = 0; j < x.size(); ++j) out_ << ',' << rate_[j];
    for (int a = 0; a < 3; ++a) out_ << ',' << actual[a];
    for (int a = 0; a < 3; ++a) out_ << ',' << desired[a];
    out_ << '\n';
    block_error_ = 0.0;
  }

  const Problem& problem_;
  const Path& path_;
  std::string csv_;
  TrackingRun& run_;
  Evaluation eval_;
  Eigen::VectorXd lower_, upper_, previous_, rate_;
  std::ostringstream out_;
  double dt_ = 0.0;
  long stride_ = 1;
  double block_error_ = 0.0;
  Sample last_{0, 0.0, 0.0};
  bool pending_ = false;
};

}  // namespace

TrackingRun run_tracking_case(const Problem& problem, const Path& path, const TrackingCase& c,
                              const std::string& backend, std::uint64_t seed,
                              const std::string& csv) {
  const Plugins& plugins = builtin_plugins();
  Config gains;  // the case's gains that this stepper has
  for (const auto& [key, value] : c.gains.entries())
    if (plugins.steppers.schema(c.stepper).find(key)) gains.set(key, value);
  const auto stepper = plugins.stepper(c.stepper, gains, backend);
  const auto disturbance = plugins.disturbance(c.noise, seed);
  SimulateOptions options;
  options.t0 = 0.0;
  options.tf = c.tf;
  options.dt = c.dt;
  options.injection = c.injection;
  options.window_set = true;
  options.window = Window{0.0, c.tf};
  options.divergence_threshold = 1e6;  // metres: far past any reachable position

  TrackingRun run;
  run.csv = csv;
  TrajectoryRecorder recorder(problem, path, csv, run);
  const Eigen::VectorXd x0 = problem.default_initial_state();
  Result result;
  if (c.formulation == Formulation::Velocity) {
    const auto* arm = dynamic_cast<const PositionTrackingProblem*>(&problem);
    if (arm == nullptr)
      throw std::invalid_argument(problem.name() + ": the velocity level needs a serial arm");
    VelocityLevel formulation(*arm);
    result = simulate(formulation, *stepper, *disturbance, x0, options, {&recorder});
  } else {
    result = simulate(problem, *stepper, *disturbance, x0, options, {&recorder});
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
  if (run.summary.status == RunStatus::Completed) return sci(max_error(run, t_begin, t_end)) + " m";
  std::ostringstream text;
  text << "stopped at t = " << (run.trace.empty() ? 0.0 : run.trace.back().t) << " ("
       << to_string(run.summary.status) << ")";
  return text.str();
}

double total_update_seconds(const Summary& summary) {
  return summary.actpu * static_cast<double>(summary.steps);
}

std::string limits_text(const std::vector<std::pair<std::string, const TrackingRun*>>& runs) {
  std::ostringstream inside, outside;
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
  std::ostringstream text;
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

std::string status_line(const std::vector<Claim>& claims) {
  int counts[3] = {0, 0, 0};
  for (const Claim& c : claims) ++counts[static_cast<int>(c.verdict)];
  std::ostringstream line;
  line << "**Status:** " << counts[0] << " of " << claims.size() << " claims confirmed, "
       << counts[1] << " partly, " << counts[2] << " not confirmed.";
  return line.str();
}

std::string claims_table(const std::vector<Claim>& claims) {
  static const char* const words[] = {"confirmed", "partly", "**not confirmed**"};
  std::ostringstream md;
  md << "| the paper says | we measure | verdict | why |\n|---|---|---|---|\n";
  // A '|' inside a cell (|ṙ_d|) would end it.
  auto cell = [](const std::string& text) {
    std::string out;
    for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  for (const Claim& c : claims)
    md << "| " << cell(c.paper) << " | " << cell(c.ours) << " | "
       << words[static_cast<int>(c.verdict)] << " | " << cell(c.why) << " |\n";
  return md.str();
}

}  // namespace tvsolve::cli
