// urdf-tracking: a URDF chain tracks a built-in path or a sampled one (docs/robots.md).
#include "tvsolve/constants.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/problems/pose_tracking.hpp"
#include "tvsolve/problems/urdf.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace tvsolve {
namespace {

// The built-in curves by name, and the curve parameter of one whole curve.
struct NamedCurve {
  const char* name;
  std::shared_ptr<const Curve> (*make)();
  double whole;
};
constexpr NamedCurve kCurves[] = {{"circle", circle_curve, 2 * kPi},
                                  {"tricuspid", tricuspid_curve, 2 * kPi},
                                  {"four-leaf-clover", four_leaf_clover_curve, 2 * kPi},
                                  {"butterfly", butterfly_curve, 12 * kPi}};

Eigen::VectorXd vector_of(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// σ_min of the task's rows of the Jacobian at q: J_v (position) or all of J (pose: at home
// the orientation error is zero, where J_l⁻¹ = I). Zero for a chain with fewer joints than rows.
double smallest_singular_value(const JointChain& chain, TrackingTask task,
                               const Eigen::VectorXd& q) {
  const Eigen::MatrixXd J = geometric_jacobian(chain, q);
  const Eigen::MatrixXd rows = task == TrackingTask::Pose ? J : Eigen::MatrixXd(J.topRows(3));
  if (rows.rows() > rows.cols()) return 0.0;
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(rows).singularValues();
  return s[s.size() - 1];
}

// The default home (docs/robots.md): the URDF's zero where the task's Jacobian is regular
// there; else the configuration of {0, π/4, −π/4}ⁿ (each clamped to its joint's limits) with
// the largest σ_min, the first in that order on ties; zero still for a chain of more than
// kMaxHomeSearchJoints joints (3ⁿ candidates) or one no candidate makes regular.
constexpr int kMaxHomeSearchJoints = 8;
constexpr double kSingular = 1e-6;

Eigen::VectorXd default_home(const JointChain& chain, TrackingTask task) {
  const int n = chain.dof();
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  double best_sigma = smallest_singular_value(chain, task, best);
  if (best_sigma >= kSingular || n > kMaxHomeSearchJoints) return best;
  const double values[] = {0.0, kPi / 4, -kPi / 4};
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  std::vector<int> digit(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd q(n);
  while (true) {
    for (int j = 0; j < n; ++j)
      q[j] = std::clamp(values[digit[static_cast<std::size_t>(j)]], lower[j], upper[j]);
    const double sigma = smallest_singular_value(chain, task, q);
    if (sigma > best_sigma) best_sigma = sigma, best = q;
    int j = n - 1;  // the next candidate: the last joint varies fastest
    while (j >= 0 && ++digit[static_cast<std::size_t>(j)] == 3) digit[static_cast<std::size_t>(j--)] = 0;
    if (j < 0) break;
  }
  return best_sigma >= kSingular ? best : Eigen::VectorXd::Zero(n);
}

std::unique_ptr<Problem> make_urdf_tracking(const Settings& s, const BackendMaker&) {
  const std::string& file = s.text("urdf");
  if (file.empty()) throw std::invalid_argument("urdf-tracking: set urdf to a URDF file");
  JointChain model = read_urdf_chain(file, s.text("base"), s.text("tip"));
  const TrackingTask task = parse_tracking_task(s.text("task"));
  Eigen::VectorXd home = default_home(model, task);
  if (s.given("home")) {
    home = vector_of(s.reals("home"));
    if (home.size() != model.dof())
      throw std::invalid_argument("urdf-tracking: home has " + std::to_string(home.size()) +
                                  " entries, the chain of " + file + " has " +
                                  std::to_string(model.dof()) + " movable joints");
  }
  model = JointChain(model.name(), model.joints(), model.tool(), home);
  auto chain = std::make_shared<const JointChain>(std::move(model));
  const Eigen::Isometry3d start = end_effector_pose(*chain, home);

  const std::string& path_name = s.text("path");
  std::shared_ptr<const Path> path;
  std::shared_ptr<const OrientationPath> orientation = constant_orientation(start.linear());
  if (path_name.rfind("csv:", 0) == 0) {
    auto sampled = read_csv_path(path_name.substr(4));
    if (task == TrackingTask::Pose && !sampled->has_orientation())
      throw std::invalid_argument("urdf-tracking: task = pose needs a path with orientations: " +
                                  path_name + " has 4 columns, not t,x,y,z,qw,qx,qy,qz");
    if (sampled->has_orientation()) orientation = sampled;
    path = sampled;
  } else {
    const NamedCurve* curve = nullptr;
    for (const NamedCurve& c : kCurves)
      if (path_name == c.name) curve = &c;
    if (curve == nullptr)
      throw std::invalid_argument("urdf-tracking: path must be circle, tricuspid, "
                                  "four-leaf-clover, butterfly or csv:FILE, got '" +
                                  path_name + "'");
    Timing timing;
    timing.profile = parse_timing_profile(s.text("timing"));
    timing.duration = s.real("T");
    timing.phi_max = s.real("phi_max") > 0.0 ? s.real("phi_max") : curve->whole;
    Placement placement;
    placement.origin = start.translation();
    if (s.given("origin")) {
      const std::vector<double> o = s.reals("origin");
      if (o.size() != 3)
        throw std::invalid_argument("urdf-tracking: origin needs 3 numbers (x,y,z), got " +
                                    std::to_string(o.size()));
      placement.origin = Eigen::Vector3d(o[0], o[1], o[2]);
    }
    placement.scale = s.real("scale");
    path = std::make_shared<const CurvePath>(curve->make(), timing, placement);
  }
  return std::make_unique<ChainTrackingProblem>("urdf-tracking", chain, task, path, orientation,
                                                home, JointLimitOptions::settings().read(s));
}

}  // namespace

void register_urdf_problems(ProblemRegistry& registry) {
  registry.add(
      "urdf-tracking", "a URDF chain's tip tracks a path, position or pose (docs/robots.md)",
      Schema()
          .text("urdf", "", "the URDF file")
          .text("base", "", "base link of the chain (default: the root)")
          .text("tip", "", "tip link of the chain (default: the single leaf)")
          .choice("task", "position", {"position", "pose"},
                  "position: 3 rows; pose: 6 rows, the orientation error as a rotation vector")
          .text("path", "circle",
                "circle, tricuspid, four-leaf-clover, butterfly, or csv:FILE "
                "(t,x,y,z[,qw,qx,qy,qz], interpolated)")
          .real("T", 5.0, "duration of a built-in path (s)", Range::above(0.0))
          .real("scale", 0.05, "size of a built-in curve (m)", Range::above(0.0))
          .real("phi_max", 0.0,
                "curve parameter reached at T (rad); 0: the whole curve (2 pi, butterfly 12 pi)",
                Range::at_least(0.0))
          .choice("timing", "smooth", {"smooth", "linear"},
                  "smooth: starts and ends at rest; linear: constant rate")
          .real_list("origin", "where a built-in curve starts (x,y,z, m); default: the tip at home")
          .real_list("home",
                     "joint values the path starts from (the default x0); default: zero, or "
                     "where zero is singular for the task the most regular of {0, pi/4, "
                     "-pi/4}^n (docs/robots.md)")
          .include(JointLimitOptions::settings().schema()),
      make_urdf_tracking);
}

}  // namespace tvsolve
