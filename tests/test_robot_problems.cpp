// The robot problem plugins: derivatives against finite differences, the
// paths' start and velocity, the Stewart platform's kinematics, and the
// registry's settings.
#include "tvsolve/problems/registration.hpp"
#include "tvsolve/constants.hpp"
#include "fd_check.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/problems/stewart.hpp"
#include "tvsolve/problems/tracking.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace tvsolve;

namespace {

// The robots layer on its own.
const ProblemRegistry& robot_problems() {
  static const ProblemRegistry registry = [] {
    ProblemRegistry r("problem");
    register_robot_problems(r);
    return r;
  }();
  return registry;
}

std::unique_ptr<Problem> create(const std::string& name, const Config& config = {}) {
  return robot_problems().create(name, config, BackendMaker{});
}

auto make(const std::string& name, Config config = {}) {
  return [=] { return create(name, config); };
}

// Arms: within ±0.3 rad of the initial configuration.
Eigen::VectorXd near_initial_configuration(std::mt19937_64& rng, const Problem& problem) {
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  Eigen::VectorXd q = problem.default_initial_state();
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += offset(rng);
  return q;
}

// Platform: legs within ±1 cm of their home lengths, where the kinematics is regular.
Eigen::VectorXd near_home_legs(std::mt19937_64& rng, const Problem& problem) {
  std::uniform_real_distribution<double> offset(-0.01, 0.01);
  Eigen::VectorXd b = problem.default_initial_state();
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] += offset(rng);
  return b;
}

// A lower bound on the smallest singular value of a matrix with full row
// rank: σ_min² = λ_min(A Aᵀ) ≥ 1 / ‖(A Aᵀ)⁻¹‖_F.
template <int Rows>
double smallest_singular_value_bound(const Eigen::Matrix<double, Rows, Eigen::Dynamic>& A) {
  const Eigen::Matrix<double, Rows, Rows> gram = A * A.transpose();
  return 1.0 / std::sqrt(gram.inverse().norm());
}

Config with(const std::string& key, const std::string& value) {
  Config c;
  c.set(key, value);
  return c;
}

}  // namespace

TVSOLVE_FD_CHECK("robot puma560-tricuspid", make("puma560-tricuspid"), near_initial_configuration)
TVSOLVE_FD_CHECK("robot panda-clover", make("panda-clover"), near_initial_configuration)
TVSOLVE_FD_CHECK("robot serial-butterfly", make("serial-butterfly"), near_initial_configuration)
TVSOLVE_FD_CHECK("robot serial-butterfly with linear timing",
                 make("serial-butterfly", with("timing", "linear")), near_initial_configuration)
TVSOLVE_FD_CHECK("robot stewart-cylinder with orientation held", make("stewart-cylinder"),
                 near_home_legs)
TVSOLVE_FD_CHECK("robot stewart-cylinder with orientation free",
                 make("stewart-cylinder", with("orientation", "free")), near_home_legs)
TVSOLVE_FD_CHECK("robot stewart-cylinder with linear timing",
                 make("stewart-cylinder", with("timing", "linear")), near_home_legs)

TEST_CASE("robot problems: the registry knows each task and its settings", "[robot]") {
  const auto& registry = robot_problems();
  for (const char* name : {"puma560-tricuspid", "panda-clover", "serial-butterfly",
                           "stewart-cylinder"}) {
    INFO(name);
    REQUIRE(registry.contains(name));
    const auto problem = create(name);
    CHECK(problem->name() == name);
    CHECK(problem->rows() == 3);
    CHECK(problem->default_initial_state().size() == problem->cols());
  }
  CHECK(create("puma560-tricuspid")->cols() == 6);
  CHECK(create("panda-clover")->cols() == 7);
  CHECK(create("serial-butterfly")->cols() == 5);
  CHECK(create("stewart-cylinder")->cols() == 6);

  CHECK_THROWS_AS(create("panda-clover", with("timing", "jerky")), std::invalid_argument);
  CHECK_THROWS_AS(create("stewart-cylinder", with("orientation", "tilted")),
                  std::invalid_argument);
  CHECK_THROWS_AS(create("puma560-tricuspid", with("T", "0")), std::invalid_argument);
  CHECK_THROWS_AS(create("puma560-tricuspid", with("scale", "-1")), std::invalid_argument);
  CHECK_THROWS_AS(create("serial-butterfly", with("q0", "0,0,0")), std::invalid_argument);
}

TEST_CASE("robot problems: every task starts on its path and at rest", "[robot]") {
  for (const std::string& name : robot_problems().names()) {
    INFO(name);
    const auto problem = create(name);
    Evaluation eval;
    prepare_evaluation(*problem, eval);
    EvalRequest all;
    all.jacobian = true;
    all.time_derivative = true;
    problem->evaluate(problem->default_initial_state(), 0.0, all, eval);
    CHECK(eval.f.norm() < 1e-12);
    CHECK(eval.f_t.norm() == 0.0);
    CHECK(smallest_singular_value_bound<3>(eval.J_f_x) > 0.05);  // full row rank: the task is well posed
  }
}

TEST_CASE("robot problems: q0 overrides the initial configuration and the path follows",
          "[robot]") {
  const auto problem = create("puma560-tricuspid", with("q0", "0.1,0.7,-3,0,0.5,0"));
  Eigen::VectorXd q0(6);
  q0 << 0.1, 0.7, -3, 0, 0.5, 0;
  CHECK(problem->default_initial_state() == q0);
  Evaluation eval;
  prepare_evaluation(*problem, eval);
  problem->evaluate(q0, 0.0, EvalRequest{}, eval);
  CHECK(eval.f.norm() < 1e-12);
}

TEST_CASE("robot problems: an unprepared evaluation is refused", "[robot]") {
  const auto problem = create("panda-clover");
  Evaluation eval;
  eval.f.resize(3);
  CHECK_THROWS_AS(problem->evaluate(problem->default_initial_state(), 0.0, EvalRequest{}, eval),
                  std::logic_error);
}

TEST_CASE("robot problems: the built-in arms start within their joint limits", "[robot]") {
  for (const SerialChain& chain : {puma560(), panda(), redundant5()}) {
    INFO(chain.name());
    CHECK(joints_outside_limits(chain, chain.home()).empty());
  }
  const SerialChain arm = panda();
  Eigen::VectorXd q = arm.home();
  q[3] = 0.0;  // joint 4 of the Panda must stay below −0.0698
  q[5] = std::nan("");
  CHECK(joints_outside_limits(arm, q) == std::vector<int>{3, 5});
}

TEST_CASE("robot problems: a chain refuses an inconsistent table", "[robot]") {
  DHJoint bad;
  bad.lower = 1.0;
  bad.upper = -1.0;
  CHECK_THROWS_AS(SerialChain("bad", DHConvention::Standard, {bad}), std::invalid_argument);
  CHECK_THROWS_AS(SerialChain("empty", DHConvention::Standard, {}), std::invalid_argument);
  CHECK_THROWS_AS(SerialChain("home", DHConvention::Standard, {DHJoint{}},
                              Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(),
                              Eigen::VectorXd::Zero(2)),
                  std::invalid_argument);
  const SerialChain arm = redundant5();
  ChainWorkspace ws(arm);
  CHECK_THROWS_AS(forward_kinematics(arm, Eigen::VectorXd::Zero(4), ws), std::invalid_argument);
  ChainWorkspace wrong(panda());
  CHECK_THROWS_AS(forward_kinematics(arm, arm.home(), wrong), std::invalid_argument);
}

TEST_CASE("robot problems: two evaluations of one problem do not share state", "[robot]") {
  // The Stewart warm start lives in each Evaluation's workspace.
  const auto problem = create("stewart-cylinder", with("orientation", "free"));
  std::mt19937_64 rng(7);
  const Eigen::VectorXd b1 = near_home_legs(rng, *problem), b2 = near_home_legs(rng, *problem);
  EvalRequest all;
  all.jacobian = true;
  auto fresh = [&](const Eigen::VectorXd& b, double t) {
    Evaluation e;
    prepare_evaluation(*problem, e);
    problem->evaluate(b, t, all, e);
    return std::make_pair(Eigen::VectorXd(e.f), Eigen::MatrixXd(e.J_f_x));
  };
  Evaluation one, two;
  prepare_evaluation(*problem, one);
  prepare_evaluation(*problem, two);
  for (int k = 0; k < 5; ++k) {
    const double t = 0.7 * k;
    problem->evaluate(b1, t, all, one);
    problem->evaluate(b2, t, all, two);
    const auto expected1 = fresh(b1, t), expected2 = fresh(b2, t);
    CHECK((one.f - expected1.first).norm() < 1e-13);
    CHECK((two.f - expected2.first).norm() < 1e-13);
    CHECK((one.J_f_x - expected1.second).norm() < 1e-11);
    CHECK((two.J_f_x - expected2.second).norm() < 1e-11);
  }
}

// ---- paths -------------------------------------------------------------------

namespace {

struct NamedPath {
  std::string label;
  std::shared_ptr<const Path> path;
  double duration;
};

std::vector<NamedPath> sample_paths() {
  Placement tilted;
  tilted.origin = Eigen::Vector3d(0.4, -0.1, 0.3);
  tilted.rotation = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  tilted.scale = 0.07;
  std::vector<NamedPath> out;
  const std::vector<std::pair<std::shared_ptr<const Curve>, double>> curves = {
      {tricuspid_curve(), 2 * kPi},
      {four_leaf_clover_curve(), 2 * kPi},
      {butterfly_curve(), 12 * kPi},
      {cylindrical_curve(), 6.0}};
  for (const auto& [curve, phi_max] : curves) {
    for (auto profile : {Timing::Profile::Smooth, Timing::Profile::Linear}) {
      Timing timing;
      timing.profile = profile;
      timing.phi_max = phi_max;
      timing.duration = 10.0;
      const bool smooth = profile == Timing::Profile::Smooth;
      out.push_back({curve->name() + (smooth ? " smooth" : " linear"),
                     std::make_shared<CurvePath>(curve, timing, tilted), timing.duration});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("path: velocity matches central differences of position", "[path]") {
  std::mt19937_64 rng(99);
  for (const NamedPath& p : sample_paths()) {
    std::uniform_real_distribution<double> time(0.0, p.duration);
    double worst = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
      const double t = time(rng), h = 1e-6;
      const Eigen::Vector3d fd = (p.path->position(t + h) - p.path->position(t - h)) / (2 * h);
      const Eigen::Vector3d v = p.path->velocity(t);
      worst = std::max(worst, (v - fd).cwiseAbs().maxCoeff() / std::max(1.0, v.cwiseAbs().maxCoeff()));
    }
    INFO(p.label << ": worst relative error " << worst);
    CHECK(worst < 1e-7);
  }
}

TEST_CASE("path: starts at its origin and the smooth timing starts and ends at rest", "[path]") {
  for (const NamedPath& p : sample_paths()) {
    INFO(p.label);
    const auto& curve_path = dynamic_cast<const CurvePath&>(*p.path);
    CHECK((p.path->position(0.0) - curve_path.placement().origin).norm() < 1e-15);
    if (curve_path.timing().profile == Timing::Profile::Smooth) {
      CHECK(p.path->velocity(0.0).norm() == 0.0);
      CHECK(p.path->velocity(p.duration).norm() == 0.0);
      // After T the reference waits at its end point.
      CHECK((p.path->position(p.duration + 3.0) - p.path->position(p.duration)).norm() == 0.0);
    }
  }
}

TEST_CASE("path: the smooth timing sweeps 0 to phi_max and the linear one is seed 001 v = 0.6 t",
          "[path]") {
  Timing smooth;
  smooth.phi_max = 12 * kPi;
  smooth.duration = 10.0;
  CHECK(smooth.phi(0.0) == 0.0);
  CHECK(smooth.phi(5.0) == Approx(6 * kPi));
  CHECK(smooth.phi(10.0) == Approx(12 * kPi));
  Timing linear;
  linear.profile = Timing::Profile::Linear;
  linear.phi_max = 6.0;
  linear.duration = 10.0;
  CHECK(linear.phi(2.5) == Approx(0.6 * 2.5));
  CHECK(linear.phi_rate(7.0) == Approx(0.6));
}

TEST_CASE("path: the curves are the formulas of the seeds", "[path]") {
  const double phi = 0.37;
  CHECK((tricuspid_curve()->point(phi) -
         Eigen::Vector3d(2 * std::cos(phi) + std::cos(2 * phi), 2 * std::sin(phi) - std::sin(2 * phi), 0))
            .norm() < 1e-15);
  const double rose = std::cos(2 * phi);
  CHECK((four_leaf_clover_curve()->point(phi) -
         Eigen::Vector3d(rose * std::cos(phi), rose * std::sin(phi), 0))
            .norm() < 1e-15);
  const double rho = std::exp(std::cos(phi)) - 2 * std::cos(4 * phi) + std::pow(std::sin(phi / 12), 5);
  CHECK((butterfly_curve()->point(phi) - Eigen::Vector3d(rho * std::sin(phi), rho * std::cos(phi), 0))
            .norm() < 1e-15);
  const double v = phi, radius = 0.2 - std::pow(0.2 * std::sin(2.5 * v), 2);
  CHECK((cylindrical_curve()->point(v) -
         Eigen::Vector3d(radius * std::cos(v), radius * std::sin(v),
                         std::pow(radius * std::sin(2.5 * v), 2) + 1))
            .norm() < 1e-15);
}

// ---- Gough–Stewart platform ----------------------------------------------------

namespace {

PlatformPose random_pose_near_home(std::mt19937_64& rng, const StewartPlatform& platform,
                                   double max_rotation) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PlatformPose pose = platform.home();
  pose.position += 0.03 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
  pose.rotation = Eigen::AngleAxisd(max_rotation * unit(rng), axis).toRotationMatrix() * pose.rotation;
  return pose;
}

}  // namespace

TEST_CASE("stewart: the symmetric geometry", "[stewart]") {
  const StewartPlatform platform = symmetric_stewart();
  const Vector6d home_lengths = platform.leg_lengths(platform.home());
  // All legs equally long at home, each spanning a 36° chord of the 0.2 m circles.
  const double chord = 2 * 0.2 * std::sin(18.0 * kPi / 180.0);
  for (int i = 0; i < 6; ++i) {
    CHECK(platform.base_anchor(i).norm() == Approx(0.2));
    CHECK(platform.platform_anchor(i).norm() == Approx(0.2));
    CHECK(home_lengths[i] == Approx(std::sqrt(0.26 * 0.26 + chord * chord)));
  }
  CHECK(smallest_singular_value_bound<6>(platform.inverse_jacobian(platform.home())) > 0.1);  // well away from a singularity
  CHECK_THROWS_AS(symmetric_stewart({0.2, 0.2, 0.0, 0.26}), std::invalid_argument);
}

TEST_CASE("stewart: inverse Jacobian against finite differences of the leg lengths", "[stewart]") {
  const StewartPlatform platform = symmetric_stewart();
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const PlatformPose pose = random_pose_near_home(rng, platform, 0.2);
    const Matrix6d M = platform.inverse_jacobian(pose);
    Matrix6d M_fd;
    const double h = 1e-6;
    for (int j = 0; j < 6; ++j) {
      PlatformPose plus = pose, minus = pose;
      if (j < 3) {
        plus.position[j] += h;
        minus.position[j] -= h;
      } else {
        // ω in the base frame: R ← exp(±h e_j) R.
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(j - 3);
        plus.rotation = Eigen::AngleAxisd(h, axis).toRotationMatrix() * pose.rotation;
        minus.rotation = Eigen::AngleAxisd(-h, axis).toRotationMatrix() * pose.rotation;
      }
      M_fd.col(j) = (platform.leg_lengths(plus) - platform.leg_lengths(minus)) / (2 * h);
    }
    CHECK((M - M_fd).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("stewart: forward kinematics inverts inverse kinematics", "[stewart]") {
  const StewartPlatform platform = symmetric_stewart();
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const PlatformPose pose = random_pose_near_home(rng, platform, 0.15);
    PlatformPose found = platform.home();  // cold start from home
    const ForwardKinematicsReport report =
        forward_kinematics(platform, platform.leg_lengths(pose), found);
    INFO("trial " << trial << ", " << report.iterations << " iterations");
    REQUIRE(report.converged);
    CHECK(report.iterations <= 8);
    CHECK((found.position - pose.position).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((found.rotation - pose.rotation).cwiseAbs().maxCoeff() < 1e-12);
    // …and, warm-started from the answer, converges at once.
    const ForwardKinematicsReport again =
        forward_kinematics(platform, platform.leg_lengths(pose), found);
    CHECK(again.iterations <= 1);
  }
}

TEST_CASE("stewart: inverse kinematics inverts forward kinematics", "[stewart]") {
  const StewartPlatform platform = symmetric_stewart();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> offset(-0.02, 0.02);
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d b = platform.leg_lengths(platform.home());
    for (int i = 0; i < 6; ++i) b[i] += offset(rng);
    PlatformPose pose = platform.home();
    REQUIRE(forward_kinematics(platform, b, pose).converged);
    CHECK((platform.leg_lengths(pose) - b).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("stewart: the held-orientation fit recovers pure translations", "[stewart]") {
  const StewartPlatform platform = symmetric_stewart();
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    const PlatformPose pose = random_pose_near_home(rng, platform, 0.0);
    Eigen::Vector3d c = platform.home().position;
    const ForwardKinematicsReport report = held_orientation_position(
        platform, platform.leg_lengths(pose), platform.home().rotation, c);
    REQUIRE(report.converged);
    CHECK(report.residual < 1e-13);
    CHECK((c - pose.position).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("stewart: seed 001 L(b E) against the two Jacobians", "[stewart]") {
  // L has the unit leg vectors as rows: the first three columns of M. For a
  // pure translation, the held-orientation J has J⁺ = L; the forward
  // Jacobian's position rows only have L as a right inverse.
  const StewartPlatform platform = symmetric_stewart();
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const PlatformPose pose = random_pose_near_home(rng, platform, 0.0);
    const Vector6d b = platform.leg_lengths(pose);
    const Matrix6d M = platform.inverse_jacobian(pose);
    const Eigen::Matrix<double, 6, 3> L = M.leftCols<3>();

    const Eigen::Matrix<double, 3, 6> J_held =
        held_orientation_jacobian(platform, b, pose.rotation, pose.position);
    // J has full row rank, so J⁺ = Jᵀ (J Jᵀ)⁻¹.
    const Eigen::Matrix<double, 6, 3> J_held_pinv =
        J_held.transpose() * (J_held * J_held.transpose()).inverse();
    CHECK((J_held_pinv - L).cwiseAbs().maxCoeff() < 1e-12);

    const Eigen::Matrix<double, 3, 6> J_free = M.inverse().topRows<3>();
    CHECK((J_free * L - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("stewart: orientation held keeps the platform level and free lets it turn", "[stewart]") {
  // Follow the path exactly with minimum-norm Newton corrections (what every
  // stepper does at convergence) and watch the platform's true orientation.
  auto max_rotation = [](const std::string& orientation) {
    const auto problem = create("stewart-cylinder", with("orientation", orientation));
    const auto& stewart = dynamic_cast<const StewartTrackingProblem&>(*problem);
    Evaluation eval;
    prepare_evaluation(*problem, eval);
    EvalRequest request;
    request.jacobian = true;
    Eigen::VectorXd b = problem->default_initial_state();
    PlatformPose pose = stewart.platform().home();
    double worst = 0.0;
    for (int k = 0; k <= 100; ++k) {
      const double t = 0.1 * k;
      for (int newton = 0; newton < 5; ++newton) {
        problem->evaluate(b, t, request, eval);
        // The minimum-norm step J⁺ f = Jᵀ (J Jᵀ)⁻¹ f (J has full row rank here).
        const Eigen::MatrixXd& J = eval.J_f_x;
        const Eigen::Matrix3d gram = J * J.transpose();
        b -= J.transpose() * gram.ldlt().solve(Eigen::Vector3d(eval.f));
      }
      REQUIRE(forward_kinematics(stewart.platform(), b, pose).converged);
      worst = std::max(worst, stewart.platform().rotation_from_home(pose));
    }
    return worst;
  };
  CHECK(max_rotation("held") < 1e-9);
  CHECK(max_rotation("free") > 1e-3);
}

TEST_CASE("stewart: unreachable leg lengths fail the evaluation, with a reason, not a throw",
          "[stewart]") {
  const auto problem = create("stewart-cylinder", with("orientation", "free"));
  Evaluation eval;
  prepare_evaluation(*problem, eval);
  Vector6d b = Vector6d::Constant(0.01);  // far shorter than the anchors allow
  EvalRequest request;
  request.jacobian = true;
  problem->evaluate(b, 1.0, request, eval);
  CHECK(eval.failed);
  CHECK_THAT(eval.failure, Catch::Contains("forward kinematics did not converge at t = 1"));
  eval.failed = false;
  // The warm start survived: a regular point evaluates normally afterwards.
  problem->evaluate(problem->default_initial_state(), 0.0, request, eval);
  CHECK(eval.f.norm() < 1e-12);
}
