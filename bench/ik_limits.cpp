// tvsolve's joint-limited formulation against Orocos KDL's ChainIkSolverPos_NR_JL
// (issue 24 item 7; docs/robots.md "Joint limits"). On each shipped model
// (models/*.urdf) and two sets of pose targets:
//
//  - paths: every sample (Δ = 0.01 s, T = 5 s) of the four built-in paths (circle,
//    tricuspid, four-leaf clover, butterfly) at the tip's initial orientation, each solve
//    started from the previous sample's solution;
//  - random: 1000 poses FK(q*) of configurations q* drawn uniformly inside the limits,
//    each solve started from q* + N(0, 0.1²) per joint, put back inside the limits;
//
// each solver solves f(q) = 0 to 1e-6 (KDL: every twist component ≤ 1e-6; tvsolve:
// ‖f‖₂ ≤ 1e-6, the stricter) in at most 100 iterations. A solve succeeds when the tip is
// within 1e-5 m and 1e-4 rad of the target and no joint is outside its limits. tvsolve
// iterates its NRI rule (u = e: a Newton step) with limits = clamp, damp or off (the
// unlimited reference); KDL's NR_JL clamps each joint to its limits after every
// pseudo-inverse step. Written: ik-limits.csv and ik-limits.md (with the machine and
// build); the counts and violations are bit-reproducible (seeded, own uniform and
// Box-Muller draws), the times are this machine's.
//
//     ik_limits [--out DIR] [--quick]     (scripts/bench-ik-limits.sh)
#include "tvsolve/builtin.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/problems/pose_tracking.hpp"
#include "tvsolve/problems/urdf.hpp"
#include "tvsolve/report/machine.hpp"

#include "kdl_urdf_chain.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace tvsolve;
using Clock = std::chrono::steady_clock;

constexpr double kSolveTolerance = 1e-6;
constexpr unsigned kMaxIterations = 100;
constexpr double kPositionTolerance = 1e-5;  // m
constexpr double kRotationTolerance = 1e-4;  // rad

struct Model {
  const char* name;
  const char* home;  // a configuration inside the limits, away from singularities
};
constexpr Model kModels[] = {
    {"puma560", "0,0.8,-2.4,0.3,0.8,0.2"},
    {"panda", "0,-0.3,0,-2.2,0,2.0,0.7853981633974483"},
    {"ur5", "0,-1.2,1.5,-1.9,-1.57,0"},
    {"iiwa7", "0,0.6,0,-1.2,0,0.8,0"},
};
constexpr const char* kPaths[] = {"circle", "tricuspid", "four-leaf-clover", "butterfly"};

// Uniform in [0, 1) and standard normal draws from the 64-bit generator alone, so that the
// targets are the same bits with every standard library.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform(rng), u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

struct Target {
  double t;  // the problem's time of this target
  Eigen::Isometry3d pose;
  Eigen::VectorXd start;  // the solve's initial guess; empty: the previous solution
};

struct Tally {
  std::string model, targets, solver;
  long solves = 0, successes = 0;
  std::vector<double> seconds;
  double max_violation = 0.0;
  long iterations = 0;
};

double violation(const JointChain& chain, const Eigen::VectorXd& q) {
  double worst = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[static_cast<std::size_t>(i)];
    worst = std::max({worst, q[i] - j.upper, j.lower - q[i]});
  }
  return worst;
}

void score(const JointChain& chain, const Target& target, const Eigen::VectorXd& q, double seconds,
           Tally& tally) {
  const Eigen::Isometry3d at = end_effector_pose(chain, q);
  const double position = (at.translation() - target.pose.translation()).norm();
  const double rotation = rotation_log(at.linear() * target.pose.linear().transpose()).norm();
  const double outside = violation(chain, q);
  ++tally.solves;
  tally.successes += position <= kPositionTolerance && rotation <= kRotationTolerance &&
                     outside <= 0.0;
  tally.seconds.push_back(seconds);
  tally.max_violation = std::max(tally.max_violation, outside);
}

KDL::JntArray jnt(const Eigen::VectorXd& q) {
  KDL::JntArray a(static_cast<unsigned>(q.size()));
  a.data = q;
  return a;
}

KDL::Frame frame(const Eigen::Isometry3d& T) {
  KDL::Frame F;
  for (int r = 0; r < 3; ++r) {
    F.p(r) = T.translation()[r];
    for (int c = 0; c < 3; ++c) F.M(r, c) = T.linear()(r, c);
  }
  return F;
}

Tally run_kdl(const std::string& file, const JointChain& chain, const std::vector<Target>& targets,
              const Eigen::VectorXd& home) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  std::string tip;
  for (const auto& [name, link] : model->links_)
    if (link->child_links.empty()) tip = name;
  const KDL::Chain kdl = tvsolve_test::kdl_chain(file, model->getRoot()->name, tip);
  KDL::ChainFkSolverPos_recursive fk(kdl);
  KDL::ChainIkSolverVel_pinv vel(kdl);
  KDL::ChainIkSolverPos_NR_JL ik(kdl, jnt(chain.lower_limits()), jnt(chain.upper_limits()), fk, vel,
                                 kMaxIterations, kSolveTolerance);
  Tally tally;
  tally.solver = "kdl-nr-jl";
  KDL::JntArray q = jnt(home), out(static_cast<unsigned>(chain.dof()));
  for (const Target& target : targets) {
    if (target.start.size() > 0) q = jnt(target.start);
    const KDL::Frame goal = frame(target.pose);
    const auto start = Clock::now();
    ik.CartToJnt(q, goal, out);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    score(chain, target, out.data, seconds, tally);
    q = out;
  }
  return tally;
}

// NRI steps on f(q, t) = 0 at the target's t, through the problem's limit policy.
Tally run_tvsolve(const Problem& problem, const JointChain& chain,
                  const std::vector<Target>& targets, const Eigen::VectorXd& home,
                  const std::string& policy) {
  const auto stepper = builtin_plugins().stepper("nri", {}, "cod");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(problem.rows());
  Tally tally;
  tally.solver = "tvsolve-" + policy;
  Eigen::VectorXd q = home;
  for (const Target& target : targets) {
    if (target.start.size() > 0) q = target.start;
    const auto start = Clock::now();
    stepper->reset(problem, q);
    for (unsigned it = 0; it < kMaxIterations; ++it) {
      const StepReport report = stepper->step(target.t, 1.0, zero);
      ++tally.iterations;
      if (!report.updated || report.residual_norm <= kSolveTolerance) break;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    q = stepper->x();
    score(chain, target, q, seconds, tally);
  }
  return tally;
}

std::vector<Target> path_targets(const Problem& problem, const JointChain& chain,
                                 const Eigen::VectorXd& home, long samples) {
  const Eigen::Matrix3d R = end_effector_pose(chain, home).linear();
  std::vector<Target> targets;
  for (long k = 0; k < samples; ++k) {
    const double t = 0.01 * static_cast<double>(k);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = R;
    pose.translation() = problem.tracked_path()->position(t);
    targets.push_back({t, pose, k == 0 ? home : Eigen::VectorXd()});
  }
  return targets;
}

// Targets i = 0, 1, … at t = i of a sampled path (its rows are the targets themselves).
std::vector<Target> random_targets(const JointChain& chain, int count, std::uint64_t seed,
                                   std::vector<SampledPath::Row>& rows) {
  std::mt19937_64 rng(seed);
  std::vector<Target> targets;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd q(chain.dof()), start(chain.dof());
    for (int j = 0; j < chain.dof(); ++j) {
      const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(j)];
      q[j] = joint.lower + uniform(rng) * (joint.upper - joint.lower);
    }
    for (int j = 0; j < chain.dof(); ++j) {
      const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(j)];
      start[j] = std::clamp(q[j] + 0.1 * normal(rng), joint.lower, joint.upper);
    }
    const Eigen::Isometry3d pose = end_effector_pose(chain, q);
    rows.push_back({static_cast<double>(i), pose.translation(), Eigen::Quaterniond(pose.linear())});
    targets.push_back({static_cast<double>(i), pose, start});
  }
  return targets;
}

std::unique_ptr<Problem> urdf_problem(const std::string& file, const Model& model,
                                      const std::string& path, const std::string& policy) {
  Config c;
  c.set("urdf", file);
  c.set("task", "pose");
  c.set("path", path);
  c.set("home", model.home);
  c.set("limits", policy);
  c.set("velocity_limits", "false");  // one IK solve is not one sample of a run
  return builtin_plugins().problems.create("urdf-tracking", c, {});
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "docs/results";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else {
      std::cerr << "usage: ik_limits [--out DIR] [--quick]\n";
      return 2;
    }
  }
  const long path_samples = quick ? 50 : 500;
  const int random_count = quick ? 50 : 1000;
  const std::string policies[] = {"clamp", "damp", "off"};
  std::vector<Tally> rows;
  for (const Model& model : kModels) {
    const std::string file = std::string(TVSOLVE_SOURCE_DIR) + "/models/" + model.name + ".urdf";
    const JointChain chain = read_urdf_chain(file);
    const auto home_problem = urdf_problem(file, model, "circle", "off");
    const Eigen::VectorXd home = home_problem->default_initial_state();
    // The paths: one problem per path and policy; the targets are its path's samples.
    std::vector<Tally> path_rows;
    for (const char* path : kPaths) {
      const auto off = urdf_problem(file, model, path, "off");
      const std::vector<Target> targets = path_targets(*off, chain, home, path_samples);
      std::vector<Tally> these{run_kdl(file, chain, targets, home)};
      for (const std::string& policy : policies)
        these.push_back(run_tvsolve(*urdf_problem(file, model, path, policy), chain, targets, home,
                                    policy));
      if (path_rows.empty()) path_rows = these;
      else
        for (std::size_t s = 0; s < these.size(); ++s) {
          Tally& all = path_rows[s];
          all.solves += these[s].solves;
          all.successes += these[s].successes;
          all.iterations += these[s].iterations;
          all.max_violation = std::max(all.max_violation, these[s].max_violation);
          all.seconds.insert(all.seconds.end(), these[s].seconds.begin(), these[s].seconds.end());
        }
    }
    for (Tally& t : path_rows) t.model = model.name, t.targets = "paths";
    rows.insert(rows.end(), path_rows.begin(), path_rows.end());
    // The random poses: a sampled path whose rows are the targets.
    std::vector<SampledPath::Row> samples;
    const std::vector<Target> targets = random_targets(chain, random_count, 24, samples);
    auto sampled = std::make_shared<const SampledPath>("random", samples, true);
    auto shared_chain = std::make_shared<const JointChain>(chain);
    std::vector<Tally> these{run_kdl(file, chain, targets, home)};
    for (const std::string& policy : policies) {
      JointLimitOptions limits;
      limits.policy = policy == "clamp" ? LimitPolicy::Clamp
                      : policy == "damp" ? LimitPolicy::Damp
                                         : LimitPolicy::Off;
      limits.velocity = false;
      const ChainTrackingProblem problem("urdf-ik", shared_chain, TrackingTask::Pose, sampled,
                                         sampled, home, limits);
      these.push_back(run_tvsolve(problem, chain, targets, home, policy));
    }
    for (Tally& t : these) t.model = model.name, t.targets = "random";
    rows.insert(rows.end(), these.begin(), these.end());
  }

  TextStream csv, md;
  csv << "model,targets,solver,solves,successes,success_rate,median_us,mean_us,max_violation_rad\n";
  md << "| model | targets | solver | solves | success (1e-5 m, 1e-4 rad, inside limits) | "
        "median µs / solve | mean µs / solve | largest limit violation (rad) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const Tally& t : rows) {
    double total = 0;
    for (double s : t.seconds) total += s;
    const double mean_us = t.solves ? 1e6 * total / static_cast<double>(t.solves) : 0.0;
    const double median_us = 1e6 * median(t.seconds);
    const double rate = t.solves ? static_cast<double>(t.successes) / static_cast<double>(t.solves) : 0.0;
    csv << t.model << "," << t.targets << "," << t.solver << "," << t.solves << "," << t.successes
        << "," << std::setprecision(6) << rate << "," << median_us << "," << mean_us << ","
        << std::setprecision(3) << t.max_violation << "\n";
    md << "| " << t.model << " | " << t.targets << " | " << t.solver << " | " << t.solves << " | "
       << std::fixed << std::setprecision(1) << 100.0 * rate << " % | " << std::setprecision(1)
       << median_us << " | " << mean_us << " | " << std::defaultfloat << std::setprecision(3)
       << t.max_violation << " |\n";
  }
  std::ofstream(out + "/ik-limits.csv") << csv.str();
  std::ofstream doc(out + "/ik-limits.md");
  doc << "# Joint-limited IK: tvsolve against KDL's ChainIkSolverPos_NR_JL\n\n"
      << "Written by `scripts/bench-ik-limits.sh` (bench/ik_limits.cpp"
      << (quick ? ", --quick" : "") << "); do not edit. " << path_samples
      << " samples of each of the 4 built-in paths (pose task, warm-started from the previous "
         "solution) and "
      << random_count
      << " random reachable poses (seed 24, started within N(0, 0.1²) rad of a configuration "
         "reaching them) per model; at most "
      << kMaxIterations << " iterations to 1e-6. Counts and violations are bit-reproducible; "
      << "the times are this machine's: " << report::machine_text() << ".\n\n"
      << md.str();
  std::cout << md.str();
  return 0;
}
