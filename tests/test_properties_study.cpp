// The study helpers (ladder, log-log fit, sweeps) and the `tvsolve study`
// commands that report them.
#include "cli_runner.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using tvsolve_test::run_cli;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("geometric ladders and their bad input", "[study]") {
  const auto dts = tvsolve::geometric_ladder(0.04, 0.5, 5);
  REQUIRE(dts.size() == 5);
  CHECK(dts[0] == 0.04);
  CHECK(dts[4] == Approx(0.0025));
  CHECK_THROWS_WITH(tvsolve::geometric_ladder(0.04, 1.0, 5), Catch::Contains("ratio != 1"));
  CHECK_THROWS_WITH(tvsolve::geometric_ladder(-1.0, 0.5, 5), Catch::Contains("first > 0"));
  CHECK_THROWS_WITH(tvsolve::geometric_ladder(1.0, 0.5, 1), Catch::Contains("count >= 2"));
}

TEST_CASE("the log-log fit recovers a power law and skips what it cannot take a log of", "[study]") {
  std::vector<double> x{1e-3, 1e-2, 1e-1, 1.0}, y;
  for (double v : x) y.push_back(3.0 * v * v);
  tvsolve::LogLogFit fit = tvsolve::fit_log_log(x, y);
  CHECK(fit.slope == Approx(2.0));
  CHECK(fit.intercept == Approx(std::log10(3.0)));
  CHECK(fit.residual < 1e-12);
  CHECK(fit.points == 4);

  y[1] *= 10;  // one point off the line by a decade
  fit = tvsolve::fit_log_log(x, y);
  CHECK(fit.residual > 0.1);

  fit = tvsolve::fit_log_log({1.0, 2.0, 4.0, 8.0}, {1.0, 0.0, NAN, 8.0});
  CHECK(fit.points == 2);
  CHECK(fit.slope == Approx(1.0));
  CHECK(std::isnan(tvsolve::fit_log_log({1.0}, {1.0}).slope));
  CHECK_THROWS(tvsolve::fit_log_log({1.0, 2.0}, {1.0}));
}

TEST_CASE("noise templates take the magnitude at every {}", "[study]") {
  CHECK(tvsolve::instantiate_noise("linear:{},{}", 2.5) == "linear:2.5,2.5");
  CHECK(tvsolve::instantiate_noise("uniform:200,{}", 1e-3) == "uniform:200,0.001");
  CHECK_THROWS_WITH(tvsolve::instantiate_noise("constant:2", 1.0), Catch::Contains("has no {}"));
}

TEST_CASE("a dt sweep measures every dt over the same interval of time", "[study]") {
  const auto problem = tvsolve::builtin_plugins().problem("rotation2x2");
  tvsolve::StudyCase c;
  c.stepper = "nri";
  c.options.tf = 3.0;
  const auto points = tvsolve::sweep_sampling_period(tvsolve::builtin_plugins(), *problem, c, {0.02, 0.01, 0.005});
  REQUIRE(points.size() == 3);
  for (const auto& p : points) {
    CHECK(p.summary.dt == p.parameter);
    CHECK(p.summary.window.t_begin == 1.5);
    CHECK(p.summary.window.t_end == 3.0);
  }
  CHECK(tvsolve::fit_points(points).slope == Approx(1.0).margin(0.01));
}

TEST_CASE("tvsolve study order writes the table, the fitted order and the plot", "[study][cli]") {
  const std::string dir = "study_cli_order";
  const auto out = run_cli("study order --problem rotation2x2 --stepper nri --stepper mni --tf 4 "
                                 "--count 5 --out " + dir);
  CHECK(out.code == 0);
  CHECK_THAT(out.text, Catch::Contains("slope 1.000") && Catch::Contains("slope 1.99"));
  const std::string md = read(dir + "/study-order-rotation2x2.md");
  CHECK_THAT(md, Catch::Contains("| nri | **1.000** |") && Catch::Contains("Regenerate: `tvsolve study order"));
  CHECK_THAT(read(dir + "/study-order-rotation2x2.csv"), Catch::StartsWith("dt,nri,nri_mean,mni,mni_mean\n0.04,"));
  CHECK(read(dir + "/study-order-rotation2x2.png").rfind("\x89PNG", 0) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("tvsolve study noise fits MSSRE against the noise magnitude", "[study][cli]") {
  const std::string dir = "study_cli_noise";
  const auto out = run_cli("study noise --stepper znn --stepper mni --noise-template constant:{} "
                                 "--magnitude-min 200 --count 3 --no-plots --out " + dir + " --name n");
  CHECK(out.code == 0);
  const std::string md = read(dir + "/n.md");
  CHECK_THAT(md, Catch::Contains("| znn (eta = 0.25) | **1.000** |") &&
                     Catch::Contains("| mni (theta = 0.25) | **0.000** |"));
  CHECK_FALSE(std::filesystem::exists(dir + "/n.png"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("tvsolve study refuses bad input with one line and exit code 2", "[study][cli][bad-input]") {
  for (const auto& [args, message] : std::initializer_list<std::pair<const char*, const char*>>{
           {"study order --count 4 --no-plots", "at least 5 values"},
           {"study order --ratio 2 --no-plots", "ratio = 2 must be in (0, 1)"},
           {"study noise --noise-template constant --no-plots", "has no {}"},
           {"study noise --ratio 0.5 --no-plots", "ratio = 0.5 must be > 1"},
           {"study order --stepper mni --theta 1.5 --no-plots", "theta = 1.5 is outside (0, 1)"},
           {"study order --set m --no-plots", "expected KEY=VALUE"}}) {
    INFO(args);
    const auto out = run_cli(args);
    CHECK(out.code == 2);
    CHECK_THAT(out.text, Catch::Contains(message));
    CHECK(std::count(out.text.begin(), out.text.end(), '\n') == 1);
  }
}
