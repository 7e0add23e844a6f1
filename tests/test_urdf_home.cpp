// urdf-tracking's default home (docs/robots.md, "URDF models"): the URDF's zero
// where the task's Jacobian is regular there; where it is singular (the UR5's
// stretched arm, the iiwa standing straight up) the most regular configuration
// of {0, π/4, −π/4}ⁿ within the limits. With it, issue 24's first done-when
// command runs as written, with no home, and tracks.
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/pose_tracking.hpp"
#include "tvsolve/problems/urdf.hpp"

#include "cli_process.hpp"

#include "urdf_model_file.hpp"

#include <catch2/catch.hpp>

#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

using namespace tvsolve;
using tvsolve_test::run_cli_process;
using tvsolve_test::ScratchFolder;

using tvsolve_test::model_file;

std::unique_ptr<Problem> urdf_problem(const std::string& model, const std::string& task) {
  Config config;
  config.set("urdf", model_file(model)).set("task", task);
  return builtin_plugins().problems.create("urdf-tracking", config, {});
}

// σ_min of the task's Jacobian at the problem's default initial state (where f's orientation
// rows are zero, so J_f_x is the geometric Jacobian's rows).
double sigma_at_home(const Problem& problem) {
  Evaluation eval;
  prepare_evaluation(problem, eval);
  EvalRequest request;
  request.jacobian = true;
  problem.evaluate(problem.default_initial_state(), 0.0, request, eval);
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(eval.J_f_x).singularValues();
  return s[s.size() - 1];
}

bool on_the_grid(const Eigen::VectorXd& q) {
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const double k = q[j] / (M_PI / 4);
    if (!(std::abs(k - std::round(k)) < 1e-15 && std::abs(k) <= 1.0)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("urdf-tracking: a singular zero gives a regular default home on the grid", "[urdf]") {
  for (const char* model : {"ur5", "iiwa7"}) {
    INFO(model);
    // The URDF's zero is singular for the pose task: an explicit zero home shows it.
    Config zero;
    zero.set("urdf", model_file(model)).set("task", "pose");
    zero.set("home", std::string(model) == "ur5" ? "0,0,0,0,0,0" : "0,0,0,0,0,0,0");
    CHECK(sigma_at_home(*builtin_plugins().problems.create("urdf-tracking", zero, {})) < 1e-6);
    const auto problem = urdf_problem(model, "pose");
    const Eigen::VectorXd home = problem->default_initial_state();
    INFO("home " << home.transpose());
    CHECK(home.norm() > 0.0);
    CHECK(on_the_grid(home));
    CHECK(sigma_at_home(*problem) > 1e-2);
  }
}

TEST_CASE("urdf-tracking: a regular zero stays the default home", "[urdf]") {
  // The PUMA's zero is regular for the position task (its wrist is singular there, not its arm).
  const auto problem = urdf_problem("puma560", "position");
  CHECK(sigma_at_home(*problem) > 1e-6);
  CHECK(problem->default_initial_state() == Eigen::VectorXd::Zero(6));
}

TEST_CASE("urdf-tracking: issue 24's first done-when command runs as written and tracks",
          "[urdf]") {
  ScratchFolder dir;
  const auto done = run_cli_process(
      {"run", "--problem", "urdf-tracking", "--set", "urdf=" + model_file("ur5"), "--set",
       "task=pose", "--set", "path=circle", "--stepper", "mni", "--dt", "0.001", "--tf", "5",
       "--noise", "constant:1", "--trace", dir / "t.csv"},
      dir / "out.txt");
  INFO(done.text);
  REQUIRE(done.code == 0);
  std::ifstream trace(dir / "t.csv");
  std::string header, line, last;
  std::getline(trace, header);
  CHECK(header == "k,t,residual,iterations,position_error,orientation_error");
  double worst = 0.0;
  while (std::getline(trace, line)) {
    double v[6];
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3],
                        &v[4], &v[5]) == 6);
    if (v[1] >= 1.0) worst = std::max(worst, v[2]);
  }
  // From the URDF's singular zero the same command ended with errors of metres and radians.
  CHECK(worst < 1e-2);
}
