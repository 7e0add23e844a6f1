// Golden tests of every experiment's assess step: each reproduction (through the registry of
// reproductions, as `tvsolve reproduce` and Python run them, where only its claims are checked)
// and study runs at full size through its library API, and its claims' verdicts and the
// numbers behind them are pinned (values from docs/results/, to the stated
// tolerance), so that a change that flips a verdict or moves a number fails
// here. Timing claims are machine-dependent: their numbers are checked for
// sense, their verdicts are not pinned (except "within the task's T", which no
// machine misses).
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/panda_clover.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/reproductions.hpp"
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/experiments/stewart.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/experiments/table1.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using namespace tvsolve::experiments;
using tvsolve::builtin_plugins;

// A claim's verdict and, relative to `rel`, its numbers.
void check_verdict(const std::vector<Claim>& claims, const std::string& key, Verdict verdict) {
  INFO("claim " << key);
  CHECK(to_string(find_claim(claims, key).verdict) == std::string(to_string(verdict)));
}
void check_number(const std::vector<Claim>& claims, const std::string& key,
                  const std::string& number, double expected, double rel) {
  INFO("claim " << key << ", number " << number);
  CHECK(find_claim(claims, key).number(number) == Approx(expected).epsilon(rel));
}

constexpr double kValue = 1e-3;  // a deterministic error, pinned to 0.1 % (4 digits of the report)

}  // namespace

TEST_CASE("Table I: the claims, their verdicts and numbers", "[golden][table1][long]") {
  const Table1Results r = compute_table1(builtin_plugins());
  const std::vector<Claim> c = assess_table1(r);
  REQUIRE(claims_of(c, "").size() == 9);
  check_verdict(c, "nri-least-accurate", Verdict::Confirmed);
  check_verdict(c, "znn-most-accurate", Verdict::Confirmed);
  check_verdict(c, "mni-order-zero-noise", Verdict::Confirmed);
  check_verdict(c, "constant-noise", Verdict::Confirmed);
  check_verdict(c, "mni-order-constant-noise", Verdict::Confirmed);
  check_verdict(c, "mni-order-linear-noise", Verdict::NotConfirmed);
  check_verdict(c, "linear-noise-nri-znn", Verdict::Partly);
  check_verdict(c, "random-noise", Verdict::Partly);

  // Orders measured from Δ = 0.01 to 0.001, to ±0.01.
  CHECK(find_claim(c, "mni-order-zero-noise").number("order") == Approx(2.0).margin(0.01));
  CHECK(find_claim(c, "nri-least-accurate").number("nri_order") == Approx(1.0).margin(0.01));
  CHECK(find_claim(c, "mni-order-constant-noise").number("order") == Approx(2.0).margin(0.01));
  CHECK(find_claim(c, "mni-order-linear-noise").number("order") == Approx(2.0).margin(0.01));
  check_number(c, "nri-least-accurate", "nri_coarse", 3.154e-2, kValue);
  check_number(c, "znn-most-accurate", "znn_coarse", 1.270e-3, kValue);
  check_number(c, "constant-noise", "mni", 2.052e-3, kValue);
  check_number(c, "constant-noise", "znn", 2.531e1, kValue);
  check_number(c, "constant-noise", "nri", 6.377e0, kValue);
  check_number(c, "linear-noise-nri-znn", "nri_growth", 2.256, 1e-3);
  check_number(c, "linear-noise-nri-znn", "znn_growth", 2.212, 1e-3);
  check_number(c, "random-noise", "mni_coarse", 5.567e-2, kValue);
  check_number(c, "random-noise", "mni_fine", 6.105e-3, kValue);
  const Claim& actpu = find_claim(c, "actpu");
  CHECK(actpu.number("spread") >= 1.0);
  CHECK(std::isfinite(actpu.number("others_over_nri")));

  // The table itself: the paper's constants and a cell over both windows.
  CHECK(table1_paper_mssre("MNI", 0.01, "zero") == 1.054e-3);
  CHECK(std::isnan(table1_paper_mssre("Ceres", 0.01, "zero")));
  const Table1Cell& cell = r.cell(0, "MNI", "zero");
  CHECK(cell.mssre(r.options.steady_state) == Approx(1.549960259).epsilon(1e-8));
  CHECK(cell.mssre(r.options.well_conditioned) == Approx(2.053037245e-3).epsilon(1e-8));
  CHECK(r.first_failure() == tvsolve::RunStatus::Completed);
}

TEST_CASE("PUMA 560: the claims, their verdicts and numbers", "[golden][puma560]") {
  const Puma560Results r = compute_puma560(builtin_plugins());
  const std::vector<Claim> c = assess_puma560(r);
  REQUIRE(claims_of(c, "").size() == 6);
  check_verdict(c, "zero-noise", Verdict::Partly);
  check_verdict(c, "mni-bound", Verdict::NotConfirmed);
  check_verdict(c, "nri-znn-fail", Verdict::Confirmed);
  check_verdict(c, "mni-joint-rates", Verdict::NotConfirmed);
  check_verdict(c, "table2-within-task", Verdict::Confirmed);
  check_number(c, "zero-noise", "largest", 3.154e-3, kValue);
  CHECK(find_claim(c, "mni-bound").number("meeting") == 0);
  check_number(c, "nri-znn-fail", "smallest", 1.311, kValue);
  CHECK(find_claim(c, "mni-joint-rates").number("spread") > 1.0);
  CHECK(find_claim(c, "table2-znn-noise").number("ratio") > 0.0);
  // The sweep: ω* where MNI's error crosses 3 mm, position and velocity level, constant noise.
  CHECK(r.omega_star[0][0] == Approx(1.73e-1).epsilon(0.01));
  CHECK(r.omega_star[1][0] == Approx(3.65).epsilon(0.01));
  CHECK(r.run(tvsolve::experiments::Level::Velocity, "ZNN", "constant").summary.status ==
        tvsolve::RunStatus::NonFinite);
}

#ifdef TVSOLVE_HAVE_CERES
// The `ceres` row (docs/ceres.md): where solving each sample to convergence
// wins and loses, on the same runs as the paper's rows.
TEST_CASE("Table I: the ceres baseline's claims, verdicts and numbers", "[golden][table1][ceres][long]") {
  const Table1Results r = compute_table1(builtin_plugins());
  REQUIRE(r.has_baseline());
  const std::vector<Claim> c = claims_of(assess_table1(r), kBaselineSource);
  REQUIRE(c.size() == 6);
  // Its own equation to Ceres' tolerances; MNI and ZNN leave a remainder, NRI's step is exact.
  check_verdict(c, "ceres-own-equation", Verdict::Partly);
  CHECK(find_claim(c, "ceres-own-equation").number("ceres_0") < 1e-10);
  CHECK(find_claim(c, "ceres-own-equation").number("ceres_1") < 1e-10);
  CHECK(find_claim(c, "ceres-own-equation").number("nri_0") < 1e-13);
  check_number(c, "ceres-own-equation", "mni_0", 3.166e-2, kValue);
  check_number(c, "ceres-own-equation", "znn_0", 3.129e-2, kValue);
  // The lag: NRI's error and order, MNI and ZNN ahead.
  check_verdict(c, "ceres-lag", Verdict::Confirmed);
  CHECK(find_claim(c, "ceres-lag").number("order") == Approx(1.0).margin(0.01));
  CHECK(find_claim(c, "ceres-lag").number("from_nri") < 1e-9);
  // Near the singular episodes it wins at Δ = 0.01 only.
  check_verdict(c, "ceres-near-singular", Verdict::Partly);
  check_number(c, "ceres-near-singular", "ceres_0", 1.312, kValue);
  check_number(c, "ceres-near-singular", "mni_0", 1.550, kValue);
  check_number(c, "ceres-near-singular", "znn_0", 1.563, kValue);
  check_number(c, "ceres-near-singular", "ceres_1", 1.658e-1, kValue);
  check_number(c, "ceres-near-singular", "mni_1", 2.359e-2, kValue);
  // It follows the noisy equation: the offset Δ·ω·√m, thousands of times MNI's.
  check_verdict(c, "ceres-noise", Verdict::Confirmed);
  check_number(c, "ceres-noise", "ceres_0", 6.377, kValue);
  check_number(c, "ceres-noise", "ceres_1", 6.342e-1, kValue);
  CHECK(find_claim(c, "ceres-noise").number("over_mni_0") > 1e3);
  // Iterations are deterministic; time is machine-dependent (sense only).
  check_verdict(c, "ceres-iterations", Verdict::Confirmed);
  check_number(c, "ceres-iterations", "lowest", 2.68, 5e-3);
  check_number(c, "ceres-iterations", "highest", 2.99, 5e-3);
  check_number(c, "ceres-iterations", "zero_coarse", 2.96, 5e-3);
  CHECK(find_claim(c, "ceres-time").number("over_nri") > 1.0);
  CHECK(iterations_per_update(r.cell(0, "NRI", "zero").summary) == 0.0);
}

TEST_CASE("PUMA 560: the ceres baseline's claims, verdicts and numbers",
          "[golden][puma560][ceres]") {
  const Puma560Results r = compute_puma560(builtin_plugins());
  const std::vector<Claim> c = claims_of(assess_puma560(r), kBaselineSource);
  REQUIRE(c.size() == 5);
  check_verdict(c, "ceres-lag", Verdict::Confirmed);
  check_number(c, "ceres-lag", "ceres", 3.158e-3, kValue);
  check_number(c, "ceres-lag", "lag", 3.158e-3, kValue);
  check_verdict(c, "ceres-velocity-level", Verdict::Confirmed);
  check_number(c, "ceres-velocity-level", "ceres", 2.319e-3, kValue);
  check_verdict(c, "ceres-noise", Verdict::Confirmed);
  check_number(c, "ceres-noise", "constant", 1.187, kValue);
  check_number(c, "ceres-noise", "linear", 1.248, kValue);
  check_number(c, "ceres-noise", "random", 1.189, kValue);
  check_verdict(c, "ceres-iterations", Verdict::Confirmed);
  check_number(c, "ceres-iterations", "zero", 2.93, 5e-3);
  check_number(c, "ceres-iterations", "noisy", 17.2, 5e-3);
  CHECK(find_claim(c, "ceres-time").number("over_nri") > 1.0);
}
#endif

TEST_CASE("Panda clover: the claims, their verdicts and numbers", "[golden][panda-clover]") {
  const std::vector<Claim> c = reproduce(builtin_plugins(), "panda-clover").claims;
  REQUIRE(c.size() == 2);
  check_verdict(c, "mni-tiny-error", Verdict::Confirmed);
  check_verdict(c, "nri-presses", Verdict::Partly);
  check_number(c, "mni-tiny-error", "noise_over_noise_free", 8.602e-4 / 7.639e-4, 2 * kValue);
  check_number(c, "nri-presses", "nri_over_mni", 16.4, 0.01);
  check_number(c, "nri-presses", "z_position", -9.96e-3, 0.01);
  check_number(c, "nri-presses", "z_velocity", -2.70e-2, 0.01);
}

TEST_CASE("Serial butterfly: the claims, their verdicts and numbers",
          "[golden][serial-butterfly]") {
  const std::vector<Claim> c = reproduce(builtin_plugins(), "serial-butterfly").claims;
  REQUIRE(c.size() == 4);
  check_verdict(c, "dtnsns-as-low-as", Verdict::Partly);
  check_verdict(c, "dtnsns-coincides", Verdict::Confirmed);
  check_verdict(c, "joints-in-range", Verdict::Confirmed);
  check_verdict(c, "others-diverge", Verdict::NotConfirmed);
  check_number(c, "dtnsns-as-low-as", "steady", 1.575e-4, kValue);
  check_number(c, "joints-in-range", "margin", 0.969, 0.01);
  check_number(c, "others-diverge", "smallest", 4.672e-3, kValue);
}

TEST_CASE("Stewart platform: the claims, their verdicts and numbers", "[golden][stewart][long]") {
  const StewartResults r = compute_stewart(builtin_plugins());
  const std::vector<Claim> c = assess_stewart(r);
  REQUIRE(c.size() == 5);
  check_verdict(c, "dtnsnp-bias", Verdict::Confirmed);
  check_verdict(c, "nrip-bias", Verdict::NotConfirmed);
  check_verdict(c, "dtnsnp-linear-order", Verdict::NotConfirmed);
  check_verdict(c, "dtnsnp-linear-hundredfold", Verdict::Partly);
  check_verdict(c, "dtnsnp-random", Verdict::Partly);
  check_number(c, "dtnsnp-bias", "steady", 3.097e-7, kValue);
  check_number(c, "nrip-bias", "steady", 1.763e-3, kValue);
  CHECK(find_claim(c, "dtnsnp-linear-order").number("survived") == 1);
  CHECK(find_claim(c, "dtnsnp-random").number("survived") == 1);
  // The forward kinematics reports failure as a status, not as NaN.
  CHECK(r.run("bias", 0, 1, "DTNSNP").summary.status == tvsolve::RunStatus::EvaluationFailed);
}

TEST_CASE("study order: the fitted orders of docs/results/study-order-rotation2x2.md",
          "[golden][study]") {
  OrderStudyOptions o;
  o.gains.set("a1", 0.7).set("a2", 0.3);
  const std::vector<SlopeFinding> s = assess_study(compute_order_study(builtin_plugins(), o));
  REQUIRE(s.size() == 5);
  // Slopes to ±0.005 of the report's; the orders the theory gives, to ±0.02.
  const double expected[] = {1.000, 1.995, 2.988, 1.994, 2.001};
  const double theory[] = {1, 2, 3, 2, 2};
  for (std::size_t i = 0; i < s.size(); ++i) {
    INFO(s[i].label);
    CHECK(s[i].fit.slope == Approx(expected[i]).margin(0.005));
    CHECK(s[i].fit.slope == Approx(theory[i]).margin(0.02));
    CHECK(s[i].fit.points == 6);
  }
  CHECK(s[3].label == "mni (theta = 0.25)");
  CHECK(s[4].label == "nsn (a1 = 0.7, a2 = 0.3)");
}

TEST_CASE("study noise: the slopes of docs/results/study-noise-constant-rotation2x2.md",
          "[golden][study]") {
  NoiseStudyOptions o;
  o.gains.set("a1", 0.7).set("a2", 0.3);
  o.count = 8;
  const std::vector<SlopeFinding> s = assess_study(compute_noise_study(builtin_plugins(), o));
  REQUIRE(s.size() == 5);
  // The integral rules reject a constant (slope 0), the others grow with it (slope 1).
  const double expected[] = {0.971, 0.999, 1.000, 0.000, 0.000};
  for (std::size_t i = 0; i < s.size(); ++i) {
    INFO(s[i].label);
    CHECK(s[i].fit.slope == Approx(expected[i]).margin(0.005));
  }
}

TEST_CASE("the registry of reproductions: names, settings checked, nearest name", "[reproduce]") {
  std::vector<std::string> names;
  for (const Reproduction& r : reproductions()) names.push_back(r.name);
  CHECK(names == std::vector<std::string>{"table1", "puma560", "panda-clover",
                                          "serial-butterfly", "stewart"});
  CHECK_THROWS_WITH(reproduce(builtin_plugins(), "puma56"),
                    Catch::Contains("unknown reproduction 'puma56' (did you mean 'puma560'?)"));
  CHECK_THROWS_WITH(reproduce(builtin_plugins(), "puma560", tvsolve::Config().set("gain", "1")),
                    Catch::Contains("reproduction 'puma560'") && Catch::Contains("gain"));
  CHECK(find_reproduction("table1").settings.find("gain") != nullptr);
}
