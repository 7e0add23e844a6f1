// The divergence rule relative to the problem's own scale (SimulateOptions::divergence_growth):
// a residual above divergence_growth times max(|f(x0, t0)|, |f(0, t0)|) stops the run as
// diverged (exit 3), at the sample where it tripped; the runs of the seed papers never trip it
// (tests/test_experiments_golden.cpp runs them under the default).
#include "tvsolve/builtin.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"

#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

using namespace tvsolve;

namespace {

RunSpec paper_linear_mni(double tf) {
  RunSpec spec;
  spec.problem = "paper-linear";
  spec.stepper = "mni";
  spec.options.dt = 0.01;
  spec.options.tf = tf;
  return spec;
}

}  // namespace

TEST_CASE("divergence: MNI's wind-up on paper-linear stops where the residual passes 1e4 times "
          "its scale",
          "[simulate][divergence]") {
  const Result r = run(builtin_plugins(), paper_linear_mni(400));
  REQUIRE(r.summary.status == RunStatus::Diverged);
  // x0 = 0: both halves of the scale are |f(0, 0)| = |q(0)| = sqrt(5).
  const double scale = r.trace.front().residual;
  CHECK(scale == Approx(std::sqrt(5.0)).epsilon(1e-15));
  const double limit = SimulateOptions{}.divergence_growth * scale;
  REQUIRE(r.trace.size() > 2);
  CHECK(r.trace.back().residual > limit);
  for (std::size_t k = 0; k + 1 < r.trace.size(); ++k) REQUIRE(r.trace[k].residual <= limit);
  CHECK(r.trace.back().k == 23808);  // t = 238.08, of the 40 000 samples
  CHECK_THAT(r.summary.message,
             Catch::Contains("grew past divergence-growth 10000 times the problem's scale 2.23607") &&
                 Catch::Contains("at k = 23808, t = 238.08"));
  CHECK(process_exit_code(r.summary.status) == 3);
  // 0 turns the rule off: the paper's rule then winds up to 7.7e6 and completes.
  RunSpec off = paper_linear_mni(400);
  off.options.divergence_growth = 0;
  const Result whole = run(builtin_plugins(), off);
  CHECK(whole.summary.status == RunStatus::Completed);
  CHECK(whole.summary.mssre > 7e6);
}

TEST_CASE("divergence: the scale is the larger of the first residual and |f(0, t0)|",
          "[simulate][divergence]") {
  // Far from the solution: the first residual is the scale, and a falling residual never trips.
  RunSpec far;
  far.problem = "rotation2x2";
  far.stepper = "nri";
  far.options.tf = 2;
  far.x0 = {1e6, -1e6};
  const Result from_far = run(builtin_plugins(), far);
  CHECK(from_far.summary.status == RunStatus::Completed);
  CHECK(from_far.trace.front().residual > 1e6);
  // At the solution (the tracking problems start on their path, |f(x0, t0)| = 0): the scale is
  // |f(0, t0)|, the distance of the zero pose's hand from the path. A tricuspid 10^6 m across is
  // out of the PUMA 560's reach: diverged, where the default path is tracked.
  RunSpec reach;
  reach.problem = "puma560-tricuspid";
  reach.problem_settings.set("scale", "1e6");
  const Result unreachable = run(builtin_plugins(), reach);
  CHECK(unreachable.trace.front().residual == 0.0);
  CHECK(unreachable.summary.status == RunStatus::Diverged);
  CHECK_THAT(unreachable.summary.message, Catch::Contains("times the problem's scale"));
  reach.problem_settings = Config();
  CHECK(run(builtin_plugins(), reach).summary.status == RunStatus::Completed);
}

TEST_CASE("divergence: a resumed run trips at the same sample, from the saved scale",
          "[simulate][divergence][checkpoint]") {
  const RunSpec spec = paper_linear_mni(400);
  RunParts parts = make_run(builtin_plugins(), spec);
  SimulateOptions o = spec.options;
  std::optional<RunState> saved;
  o.checkpoint_every = 20000;
  o.checkpoint = [&saved](const RunState& state) { saved = state; };
  const Result whole = simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, o);
  REQUIRE(saved);
  CHECK(saved->residual_scale == Approx(std::sqrt(5.0)).epsilon(1e-15));
  RunParts again = make_run(builtin_plugins(), spec);
  const Result resumed =
      resume(*again.problem, *again.stepper, *again.disturbance, spec.options, *saved);
  CHECK(resumed.summary.status == RunStatus::Diverged);
  CHECK(resumed.summary.message == whole.summary.message + " (resumed at k = 20000)");
  CHECK(resumed.trace.back().k == whole.trace.back().k);
}

TEST_CASE("divergence: divergence_growth is 0 or a finite factor >= 1", "[simulate][bad-input]") {
  for (const double bad : {0.5, -1.0, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    SimulateOptions o;
    o.divergence_growth = bad;
    std::string why;
    CHECK_FALSE(o.IsValid(&why));
    CHECK_THAT(why, Catch::Contains("divergence_growth") && Catch::Contains("finite factor >= 1"));
  }
  SimulateOptions off;
  off.divergence_growth = 0;
  CHECK(off.IsValid(nullptr));
}

TEST_CASE("divergence: the tool exits 3 with the sample where the rule tripped, and "
          "--divergence-growth sets it",
          "[cli][divergence]") {
  using tvsolve_test::run_cli;
  const auto grown = run_cli("run --problem paper-linear --stepper mni --dt 0.01 --tf 400");
  CHECK(grown.code == 3);
  CHECK_THAT(grown.text, Catch::Contains("tvsolve: diverged") &&
                             Catch::Contains("grew past divergence-growth 10000") &&
                             Catch::Contains("at k = 23808, t = 238.08"));
  const auto off =
      run_cli("run --problem paper-linear --stepper mni --dt 0.01 --tf 400 --divergence-growth 0");
  CHECK(off.code == 0);
  const auto tighter = run_cli("run --problem paper-linear --stepper mni --dt 0.01 --tf 400 "
                               "--divergence-growth 1000");
  CHECK(tighter.code == 3);
  CHECK_THAT(tighter.text, Catch::Contains("divergence-growth 1000 times"));
  const auto unreachable = run_cli("run --problem puma560-tricuspid --scale 1e6");
  CHECK(unreachable.code == 3);
  CHECK_THAT(unreachable.text, Catch::Contains("tvsolve: diverged"));
  const auto bad = run_cli("run --divergence-growth 0.5");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text, Catch::Contains("divergence-growth = 0.5 must be 0"));
}
