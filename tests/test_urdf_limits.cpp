// urdf-tracking's joint limits (issue 24 item 3, docs/robots.md "Joint limits"): a run
// that pushes into a limit keeps every sample inside the position and velocity limits
// with every common-form rule; a limit that blocks the path ends the run with status
// joint-limit at the very sample whose unlimited update would have left the range,
// naming the joint; null-space centring brings a redundant arm toward its joint
// centres without changing the task error; Chan & Dubey's gradient against finite
// differences; bad settings refused with one line.
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/joint_limits.hpp"
#include "tvsolve/problems/pose_tracking.hpp"
#include "tvsolve/problems/urdf.hpp"
#include "tvsolve/simulate.hpp"

#include "cli_process.hpp"

#include "urdf_model_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace tvsolve;
using tvsolve_test::run_cli_process;
using tvsolve_test::ScratchFolder;

using tvsolve_test::model_file;

// A four-joint arm (yaw, then three pitches; 0.25 m links) with a short branch after
// the third joint: tip "tool" gives a redundant chain for the position task (4 joints,
// 3 rows), tip "elbow_tip" a square one (3 joints).
std::string test_arm(const std::string& j3_limits, const std::string& j4_limits,
                     double j4_velocity = 2.0) {
  auto joint = [](const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& axis, double z, const std::string& limits, double velocity) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 " + std::to_string(z) +
           "\"/><axis xyz=\"" + axis + "\"/><limit " + limits + " velocity=\"" +
           std::to_string(velocity) + "\" effort=\"1\"/></joint>";
  };
  const std::string wide = "lower=\"-3\" upper=\"3\"";
  return "<robot name=\"test_arm\"><link name=\"base\"/><link name=\"l1\"/><link name=\"l2\"/>"
         "<link name=\"l3\"/><link name=\"l4\"/><link name=\"tool\"/><link name=\"elbow_tip\"/>" +
         joint("j1", "base", "l1", "0 0 1", 0.1, wide, 2.0) +
         joint("j2", "l1", "l2", "0 1 0", 0.2, wide, 2.0) +
         joint("j3", "l2", "l3", "0 1 0", 0.25, j3_limits, 2.0) +
         joint("j4", "l3", "l4", "0 1 0", 0.25, j4_limits, j4_velocity) +
         "<joint name=\"t\" type=\"fixed\"><parent link=\"l4\"/><child link=\"tool\"/>"
         "<origin xyz=\"0 0 0.15\"/></joint>"
         "<joint name=\"e\" type=\"fixed\"><parent link=\"l3\"/><child link=\"elbow_tip\"/>"
         "<origin xyz=\"0 0 0.25\"/></joint></robot>";
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::unique_ptr<Problem> urdf_problem(const Config& config) {
  return builtin_plugins().problems.create("urdf-tracking", config, {});
}

// Every sample's joint values, as the driver hands them to the observers.
class JointRecorder final : public Observer {
 public:
  void on_sample(const Sample& sample, const Eigen::VectorXd& x) override {
    samples.push_back(sample);
    states.push_back(x);
  }
  std::vector<Sample> samples;
  std::vector<Eigen::VectorXd> states;
};

struct Run {
  Result result;
  JointRecorder record;
};

Run run(const Problem& problem, const std::string& rule, double dt, double tf) {
  Run r;
  const auto stepper = builtin_plugins().stepper(rule, {}, "cod");
  const auto noise = make_zero_disturbance();
  SimulateOptions options;
  options.dt = dt;
  options.tf = tf;
  r.result = simulate(problem, *stepper, *noise, problem.default_initial_state(), options,
                      {&r.record});
  return r;
}

Config arm_config(const std::string& urdf, const std::string& tip, const std::string& limits) {
  Config c;
  c.set("urdf", urdf);
  c.set("tip", tip);
  c.set("home", "0,0.5,0.9,0.5");
  if (tip == "elbow_tip") c.set("home", "0,0.5,0.9");
  c.set("path", "circle");
  c.set("scale", "0.08");
  c.set("limits", limits);
  return c;
}

}  // namespace

TEST_CASE("joint limits: Chan-Dubey's gradient matches finite differences of H", "[urdf][limits]") {
  const JointChain panda = read_urdf_chain(model_file("panda"));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(panda.dof());
    for (int i = 0; i < panda.dof(); ++i) {
      const ChainJoint& j = panda.joints()[static_cast<std::size_t>(i)];
      q[i] = j.lower + unit(rng) * (j.upper - j.lower);
    }
    const Eigen::VectorXd g = joint_limit_gradient(panda, q);
    for (int i = 0; i < panda.dof(); ++i) {
      const double h = 1e-6;
      Eigen::VectorXd up = q, down = q;
      up[i] += h;
      down[i] -= h;
      const double fd = (joint_limit_measure(panda, up) - joint_limit_measure(panda, down)) / (2 * h);
      CHECK(std::abs(fd - g[i]) <= 1e-6 * (1 + std::abs(g[i])));
    }
  }
  Eigen::VectorXd at_limit = Eigen::VectorXd::Zero(panda.dof());
  at_limit[3] = panda.joints()[3].upper;
  CHECK(std::isinf(joint_limit_measure(panda, at_limit)));
}

TEST_CASE("joint limits: a run that pushes into a limit keeps every sample inside it, with "
          "every rule",
          "[urdf][limits]") {
  ScratchFolder dir;
  // j4 may move in [0.45, 0.6] only: the circle asks for more.
  write(dir / "arm.urdf", test_arm("lower=\"-3\" upper=\"3\"", "lower=\"0.45\" upper=\"0.6\""));
  const double dt = 0.01, tf = 5.0;
  const auto off = urdf_problem(arm_config(dir / "arm.urdf", "tool", "off"));
  const Run free_run = run(*off, "nri", dt, tf);
  REQUIRE(free_run.result.summary.status == RunStatus::Completed);
  double reach = -1e300, low = 1e300;
  for (const auto& x : free_run.record.states) reach = std::max(reach, x[3]), low = std::min(low, x[3]);
  INFO("unlimited j4 in [" << low << ", " << reach << "]");
  REQUIRE((reach > 0.6 || low < 0.45));  // the path pushes j4 out of its range

  for (const char* policy : {"clamp", "damp"}) {
    const auto limited = urdf_problem(arm_config(dir / "arm.urdf", "tool", policy));
    REQUIRE(limited->limits_steps());
    for (const char* rule : {"nri", "znn", "zdt", "mni", "nsn"}) {
      INFO(policy << ", " << rule);
      const Run r = run(*limited, rule, dt, tf);
      const Run u = run(*off, rule, dt, tf);
      INFO(r.result.summary.message);
      // j1..j3 make up what j4 cannot: the run completes, tracking as well as without limits.
      CHECK(r.result.summary.status == RunStatus::Completed);
      CHECK(r.result.summary.mssre <= 1.1 * u.result.summary.mssre + 1e-9);
      bool touched = false;
      for (std::size_t k = 0; k < r.record.states.size(); ++k) {
        const Eigen::VectorXd& x = r.record.states[k];
        CHECK(x[3] >= 0.45);
        CHECK(x[3] <= 0.6);
        touched = touched || x[3] == 0.45 || x[3] == 0.6;
        if (k > 0) CHECK((x - r.record.states[k - 1]).cwiseAbs().maxCoeff() <= 2.0 * dt * (1 + 1e-12));
      }
      // clamp rides on the limit; damp slows j4 down before it (Chan & Dubey's point).
      if (std::string(policy) == "clamp") CHECK(touched);
    }
  }
}

TEST_CASE("joint limits: a velocity limit holds at every sample", "[urdf][limits]") {
  ScratchFolder dir;
  // j4 no faster than 0.05 rad/s: 5e-4 rad a sample at dt = 0.01.
  write(dir / "arm.urdf", test_arm("lower=\"-3\" upper=\"3\"", "lower=\"-3\" upper=\"3\"", 0.05));
  const auto problem = urdf_problem(arm_config(dir / "arm.urdf", "tool", "clamp"));
  const Run r = run(*problem, "mni", 0.01, 5.0);
  INFO(r.result.summary.message);
  CHECK(r.result.summary.status == RunStatus::Completed);
  double fastest = 0;
  for (std::size_t k = 1; k < r.record.states.size(); ++k)
    fastest = std::max(fastest, std::abs(r.record.states[k][3] - r.record.states[k - 1][3]));
  CHECK(fastest <= 0.05 * 0.01 * (1 + 1e-12));
  CHECK(fastest >= 0.05 * 0.01 * (1 - 1e-9));  // the limit was reached
  // Without the velocity limit the same run moves j4 faster.
  Config unlimited = arm_config(dir / "arm.urdf", "tool", "clamp");
  unlimited.set("velocity_limits", "false");
  const Run u = run(*urdf_problem(unlimited), "mni", 0.01, 5.0);
  double fastest_free = 0;
  for (std::size_t k = 1; k < u.record.states.size(); ++k)
    fastest_free = std::max(fastest_free, std::abs(u.record.states[k][3] - u.record.states[k - 1][3]));
  CHECK(fastest_free > 2 * fastest);
}

TEST_CASE("joint limits: a limit that blocks the path stops the run at its sample, naming the "
          "joint",
          "[urdf][limits]") {
  ScratchFolder dir;
  // The square chain j1..j3 (tip elbow_tip): nothing can make up for j3.
  write(dir / "arm.urdf", test_arm("lower=\"0.85\" upper=\"0.95\"", "lower=\"-3\" upper=\"3\""));
  const double dt = 0.01, tf = 5.0;
  const Run free_run = run(*urdf_problem(arm_config(dir / "arm.urdf", "elbow_tip", "off")), "nri",
                           dt, tf);
  // The first sample k whose update x_{k+1} leaves [0.85, 0.95].
  long first_out = -1;
  for (std::size_t k = 1; k < free_run.record.states.size() && first_out < 0; ++k) {
    const double q3 = free_run.record.states[k][2];
    if (q3 < 0.85 || q3 > 0.95) first_out = static_cast<long>(k) - 1;
  }
  REQUIRE(first_out > 0);
  for (const char* policy : {"clamp", "damp"}) {
    INFO(policy);
    const Run r =
        run(*urdf_problem(arm_config(dir / "arm.urdf", "elbow_tip", policy)), "nri", dt, tf);
    INFO(r.result.summary.message);
    CHECK(r.result.summary.status == RunStatus::JointLimit);
    CHECK(process_exit_code(r.result.summary.status) == 10);
    CHECK(r.result.summary.samples == first_out + 1);  // stopped at that sample, not later
    CHECK_THAT(r.result.summary.message, Catch::Contains("joint 'j3' at its"));
    CHECK_THAT(r.result.summary.message,
               Catch::Contains("at k = " + std::to_string(first_out) + ","));
    // Up to there the limited run is the unlimited one, bit for bit.
    for (long k = 0; k <= first_out; ++k)
      CHECK(r.record.states[static_cast<std::size_t>(k)] ==
            free_run.record.states[static_cast<std::size_t>(k)]);
  }
  SECTION("through the tool: exit 10 and a summary line naming the joint") {
    const auto done = run_cli_process(
        {"run", "--problem", "urdf-tracking", "--set", "urdf=" + (dir / "arm.urdf"), "--set",
         "tip=elbow_tip", "--set", "home=0,0.5,0.9", "--set", "scale=0.08", "--set",
         "limits=clamp", "--stepper", "nri", "--dt", "0.01", "--tf", "5"},
        dir / "out.txt");
    INFO(done.text);
    CHECK(done.code == 10);
    CHECK_THAT(done.text, Catch::Contains("tvsolve: joint-limit — joint 'j3' at its"));
    CHECK_THAT(done.text, Catch::Contains("at k = " + std::to_string(first_out) + ","));
  }
}

TEST_CASE("joint limits: null-space centring brings a redundant arm toward its joint centres "
          "and leaves the task error alone",
          "[urdf][limits]") {
  for (const char* model : {"iiwa7", "panda"}) {
    INFO(model);
    Config config;
    config.set("urdf", model_file(model));
    config.set("task", "position");
    config.set("path", "circle");
    config.set("home", std::string(model) == "panda" ? "0.5,-0.3,0.4,-2.2,0.3,2.0,0.2"
                                                     : "0.5,0.6,0.4,-1.0,0.3,0.8,0.2");
    config.set("limits", "clamp");
    const auto plain = urdf_problem(config);
    config.set("centring", "0.01");
    const auto centred = urdf_problem(config);
    const auto* chain = dynamic_cast<const ChainTrackingProblem*>(centred.get());
    REQUIRE(chain != nullptr);
    const Eigen::VectorXd centre = chain->limiter().centres();
    const Run a = run(*plain, "mni", 0.01, 5.0);
    const Run b = run(*centred, "mni", 0.01, 5.0);
    REQUIRE(a.result.summary.status == RunStatus::Completed);
    REQUIRE(b.result.summary.status == RunStatus::Completed);
    const double start = (a.record.states.front() - centre).norm();
    const double without = (a.record.states.back() - centre).norm();
    const double with = (b.record.states.back() - centre).norm();
    INFO("distance to the centres: start " << start << ", without " << without << ", with " << with);
    CHECK(with < 0.95 * without);  // what the position task leaves free of q − q_c shrinks
    double worst = 0;
    for (std::size_t k = 0; k < a.record.samples.size(); ++k)
      worst = std::max(worst, std::abs(a.record.samples[k].residual - b.record.samples[k].residual));
    INFO("largest change of the residual " << worst);
    CHECK(worst < 1e-4);
  }
}

TEST_CASE("joint limits: bad settings are refused with one line", "[urdf][limits]") {
  const std::pair<std::vector<std::pair<const char*, const char*>>, const char*> cases[] = {
      {{{"limits", "hard"}}, "limits"},
      {{{"limits", "clamp"}, {"centring", "2"}}, "centring"},
      {{{"limits", "off"}, {"centring", "0.1"}}, "needs limits = clamp or damp"},
      {{{"limits", "clamp"}, {"limit_tolerance", "0"}}, "limit_tolerance"},
      {{{"limits", "clamp"}, {"velocity_limits", "maybe"}}, "velocity_limits"},
      {{{"limits", "clamp"}, {"task", "pose"}, {"centring", "0.1"}, {"urdf", "ur5"}},
       "needs a redundant chain"},
      {{{"limits", "clamp"}, {"home", "0,2.5,0,-2,0,0,0"}}, "joint 'iiwa_joint_2' is at 2.5"},
  };
  for (const auto& [settings, says] : cases) {
    Config config;
    config.set("urdf", model_file("iiwa7"));
    for (const auto& [key, value] : settings)
      config.set(key, std::string(key) == "urdf" ? model_file(value) : value);
    INFO(says);
    CHECK_THROWS_WITH(urdf_problem(config), Catch::Contains(says));
  }
  ScratchFolder dir;
  const auto done = run_cli_process({"run", "--problem", "urdf-tracking", "--set",
                                     "urdf=" + model_file("iiwa7"), "--set", "limits=hard"},
                                    dir / "out.txt");
  CHECK(done.code == 2);
  CHECK(std::count(done.text.begin(), done.text.end(), '\n') <= 1);
  SECTION("an x0 outside the limits ends the first sample, naming the joint") {
    Config config;
    config.set("urdf", model_file("iiwa7"));
    config.set("limits", "damp");
    const auto problem = urdf_problem(config);
    Eigen::VectorXd x0 = problem->default_initial_state();
    x0[3] = 2.5;  // iiwa_joint_4: ±120°
    const auto stepper = builtin_plugins().stepper("mni", {}, "cod");
    const auto noise = make_zero_disturbance();
    SimulateOptions options;
    options.tf = 0.1;
    const Result r = simulate(*problem, *stepper, *noise, x0, options);
    CHECK(r.summary.status == RunStatus::JointLimit);
    CHECK(r.summary.samples == 1);
    CHECK_THAT(r.summary.message, Catch::Contains("joint 'iiwa_joint_4' is at 2.5, outside"));
  }
#ifdef TVSOLVE_HAVE_CERES
  SECTION("a stepper that cannot keep the limits refuses them") {
    Config config;
    config.set("urdf", model_file("iiwa7"));
    config.set("limits", "clamp");
    const auto problem = urdf_problem(config);
    const auto ceres = builtin_plugins().stepper("ceres", {}, "cod");
    const auto noise = make_zero_disturbance();
    SimulateOptions options;
    options.tf = 0.1;
    CHECK_THROWS_WITH(simulate(*problem, *ceres, *noise, problem->default_initial_state(), options),
                      Catch::Contains("set the problem's limits to off"));
  }
#endif
}
