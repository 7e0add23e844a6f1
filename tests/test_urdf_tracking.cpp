// urdf-tracking: its derivatives against finite differences (the pose task's
// orientation rows included), the sampled path, the run of issue 24's
// done-when, and hostile URDFs refused with one line and exit status 2.
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/pose_tracking.hpp"
#include "tvsolve/problems/urdf.hpp"

#include "cli_process.hpp"
#include "fd_check.hpp"

#include "urdf_model_file.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <string>

namespace {

using namespace tvsolve;
using tvsolve_test::run_cli_process;
using tvsolve_test::ScratchFolder;

using tvsolve_test::model_file;

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::unique_ptr<Problem> urdf_problem(const Config& config) {
  return builtin_plugins().problems.create("urdf-tracking", config, {});
}

int lines_of(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n + (!text.empty() && text.back() != '\n');
}

}  // namespace

TEST_CASE("urdf-tracking: J_f_x and f_t match finite differences, position and pose", "[urdf]") {
  for (const char* task : {"position", "pose"}) {
    for (const char* model : {"ur5", "iiwa7", "panda"}) {
      INFO(task << " " << model);
      Config config;
      config.set("urdf", model_file(model));
      config.set("task", task);
      config.set("path", "tricuspid");
      const auto problem = urdf_problem(config);
      CHECK(problem->rows() == (std::string(task) == "pose" ? 6 : 3));
      std::mt19937_64 rng(7);
      for (int trial = 0; trial < 5; ++trial) {
        // Near the start, so that the orientation error stays well inside (0, pi).
        const Eigen::VectorXd x = problem->default_initial_state() +
                                  0.3 * tvsolve_test::normal_state(rng, *problem);
        const auto e = tvsolve_test::derivative_errors(*problem, x, 0.4 + 0.7 * trial);
        CHECK(e.jacobian < 1e-7);
        CHECK(e.time_derivative < 1e-7);
      }
    }
  }
}

TEST_CASE("urdf-tracking: a sampled pose path's rates match finite differences", "[urdf]") {
  ScratchFolder dir;
  // Quaternions not normalized (the reader normalizes them), a header line.
  write(dir / "path.csv",
        "t,x,y,z,qw,qx,qy,qz\n0,0.4,0.1,0.5,1,0,0,0\n1,0.45,0.12,0.5,2,0.2,0,0.1\n"
        "2.5,0.4,0.2,0.55,0.9,0.1,0.3,0\n");
  const auto path = read_csv_path(dir / "path.csv");
  REQUIRE(path->has_orientation());
  CHECK((path->position(1.0) - Eigen::Vector3d(0.45, 0.12, 0.5)).norm() < 1e-15);
  CHECK((path->position(0.5) - Eigen::Vector3d(0.425, 0.11, 0.5)).norm() < 1e-15);
  CHECK(path->velocity(3.0).norm() == 0.0);
  const Eigen::Quaterniond q1 = Eigen::Quaterniond(2, 0.2, 0, 0.1).normalized();
  CHECK((path->orientation(1.0) - q1.toRotationMatrix()).cwiseAbs().maxCoeff() < 1e-14);
  const double h = 1e-6;
  for (double t : {0.3, 1.7, 2.2}) {
    const Eigen::Matrix3d dR = (path->orientation(t + h) - path->orientation(t - h)) / (2 * h);
    // Ṙ = [ω]× R
    const Eigen::Matrix3d W = dR * path->orientation(t).transpose();
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    CHECK((w - path->angular_velocity(t)).norm() < 1e-8);
    CHECK(((path->position(t + h) - path->position(t - h)) / (2 * h) - path->velocity(t)).norm() <
          1e-8);
  }
  Config config;
  config.set("urdf", model_file("ur5"));
  config.set("task", "pose");
  config.set("path", "csv:" + (dir / "path.csv"));
  config.set("home", "0,-1.2,1.5,-1.9,-1.57,0");
  const auto problem = urdf_problem(config);
  const auto e = tvsolve_test::derivative_errors(*problem, problem->default_initial_state(), 1.3);
  CHECK(e.jacobian < 1e-7);
  CHECK(e.time_derivative < 1e-7);
}

TEST_CASE("urdf-tracking: bad sampled paths are refused, naming the line", "[urdf]") {
  ScratchFolder dir;
  const std::pair<const char*, const char*> cases[] = {
      {"0,0,0,0\n", "at least 2 rows"},
      {"0,0,0,0\n0,1,1,1\n", "does not increase"},
      {"0,0,0,0\n1,1,1\n", "path.csv:2: expected 4 columns"},
      {"0,0,0,0\n1,1,nan,1\n", "path.csv:2 column 3"},
      {"0,0,0,0,1,0,0,0\n1,1,1,1,0,0,0,0\n", "quaternion is zero"},
  };
  for (const auto& [text, why] : cases) {
    INFO(text);
    write(dir / "path.csv", text);
    CHECK_THROWS_WITH(read_csv_path(dir / "path.csv"), Catch::Contains(why));
  }
}

TEST_CASE("urdf-tracking: the UR5 tracks a circle in pose with MNI under constant noise",
          "[urdf]") {
  ScratchFolder dir;
  const auto done = run_cli_process(
      {"run", "--problem", "urdf-tracking", "--set", "urdf=" + model_file("ur5"), "--set",
       "task=pose", "--set", "path=circle", "--set", "home=0,-1.2,1.5,-1.9,-1.57,0", "--stepper",
       "mni", "--dt", "0.001", "--tf", "5", "--noise", "constant:1", "--trace", dir / "t.csv"},
      dir / "out.txt");
  INFO(done.text);
  REQUIRE(done.code == 0);
  std::ifstream trace(dir / "t.csv");
  std::string header, line, last;
  std::getline(trace, header);
  CHECK(header == "k,t,residual,iterations,position_error,orientation_error");
  long rows = 0;
  while (std::getline(trace, line)) {
    last = line;
    ++rows;
  }
  CHECK(rows == 5000);  // t in [0, 5)
  // The residual is the norm of the two parts; MNI's constant-noise error is O(dt).
  double v[6];
  REQUIRE(std::sscanf(last.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                      &v[5]) == 6);
  CHECK(v[2] == Approx(std::hypot(v[4], v[5])).epsilon(1e-12));
  CHECK(v[2] < 1e-2);
}

TEST_CASE("urdf-tracking: the default home is zero; a wrong home or tip is refused", "[urdf]") {
  Config config;  // zero where it is regular (test_urdf_home.cpp: where it is singular)
  config.set("urdf", model_file("puma560"));
  CHECK(urdf_problem(config)->default_initial_state() == Eigen::VectorXd::Zero(6));
  config.set("home", "1,2");
  CHECK_THROWS_WITH(urdf_problem(config), Catch::Contains("home has 2 entries"));
  Config tip;
  tip.set("urdf", model_file("iiwa7"));
  tip.set("tip", "link3");
  CHECK(urdf_problem(tip)->cols() == 3);  // base_link to link3: three joints
  tip.set("base", "link3");
  tip.set("tip", "link1");
  CHECK_THROWS_WITH(urdf_problem(tip), Catch::Contains("'link3' is not above link 'link1'"));
}

// Each hostile file: `tvsolve run` exits 2 with one line that names the fault.
TEST_CASE("urdf-tracking: hostile URDFs exit 2 with one line", "[urdf]") {
  const std::string link = "<link name=\"a\"/><link name=\"b\"/>";
  auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/>" + extra + "</joint>";
  };
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  auto robot = [](const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; };
  struct Case {
    const char* what;
    std::string text;
    const char* says;
  };
  std::string huge(kMaxUrdfBytes + 1, ' ');
  const Case cases[] = {
      {"malformed XML", "<robot name=\"r\"><link name=\"a\">", "not a valid URDF"},
      {"not XML", "\x01\x02 hello", "not a valid URDF"},
      {"empty", "", "not a valid URDF"},
      {"no robot element", "<foo/>", "not a valid URDF"},
      {"a cycle", robot(link + joint("j1", "revolute", "a", "b", limit) +
                        joint("j2", "revolute", "b", "a", limit)),
       "not a valid URDF"},
      {"a joint to a missing link", robot(link + joint("j1", "revolute", "a", "c", limit)),
       "not a valid URDF"},
      {"only fixed joints", robot(link + joint("j1", "fixed", "a", "b")), "no movable joint"},
      {"a single link", robot("<link name=\"a\"/>"), "no movable joint"},
      {"a NaN origin",
       robot(link + joint("j1", "revolute", "a", "b", "<origin xyz=\"nan 0 0\"/>" + limit)),
       "[nan]"},
      {"an infinite rpy",
       robot(link + joint("j1", "revolute", "a", "b", "<origin rpy=\"0 inf 0\"/>" + limit)),
       "[inf]"},
      {"an overflowing number",
       robot(link + joint("j1", "revolute", "a", "b", "<origin xyz=\"1e999 0 0\"/>" + limit)),
       "not a valid URDF"},
      {"a zero axis", robot(link + joint("j1", "revolute", "a", "b", "<axis xyz=\"0 0 0\"/>" + limit)),
       "j1"},
      {"a floating joint", robot(link + joint("j1", "floating", "a", "b")), "floating"},
      {"a planar joint", robot(link + joint("j1", "planar", "a", "b", "<axis xyz=\"0 0 1\"/>")),
       "planar"},
      {"a mimic joint",
       robot("<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>" +
             joint("j1", "revolute", "a", "b", limit) +
             joint("j2", "revolute", "b", "c", limit + "<mimic joint=\"j1\"/>")),
       "mimic"},
      {"a revolute joint without limits", robot(link + joint("j1", "revolute", "a", "b")),
       "not a valid URDF"},
      {"lower above upper",
       robot(link + joint("j1", "revolute", "a", "b",
                          "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>")),
       "lower limit above upper"},
      {"a huge file", huge, "bytes is more than the"},
  };
  ScratchFolder dir;
  for (const Case& c : cases) {
    INFO(c.what);
    write(dir / "r.urdf", c.text);
    const auto done = run_cli_process({"run", "--problem", "urdf-tracking", "--set",
                                       "urdf=" + (dir / "r.urdf")},
                                      dir / "out.txt");
    INFO(done.text);
    CHECK(done.code == 2);
    CHECK(lines_of(done.text) == 1);
    CHECK_THAT(done.text, Catch::Contains(c.says));
  }
  SECTION("a missing file, a missing link, several leaves") {
    const auto missing = run_cli_process(
        {"run", "--problem", "urdf-tracking", "--set", "urdf=" + (dir / "none.urdf")},
        dir / "out.txt");
    CHECK(missing.code == 2);
    CHECK(lines_of(missing.text) == 1);
    const auto no_link = run_cli_process({"run", "--problem", "urdf-tracking", "--set",
                                          "urdf=" + model_file("ur5"), "--set", "tip=hand"},
                                         dir / "out.txt");
    CHECK(no_link.code == 2);
    CHECK(lines_of(no_link.text) == 1);
    CHECK_THAT(no_link.text, Catch::Contains("no link named 'hand'"));
    write(dir / "fork.urdf",
          robot("<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>" +
                joint("j1", "revolute", "a", "b", limit) + joint("j2", "revolute", "a", "c", limit)));
    const auto fork = run_cli_process(
        {"run", "--problem", "urdf-tracking", "--set", "urdf=" + (dir / "fork.urdf")},
        dir / "out.txt");
    CHECK(fork.code == 2);
    CHECK(lines_of(fork.text) == 1);
    CHECK_THAT(fork.text, Catch::Contains("2 leaf links (b, c): set tip"));
  }
}
