// Golden tests of every experiment's assess step: each reproduction of the registry of
// reproductions runs at full size through the registry (as `tvsolve reproduce` and Python run
// it), and its claims' verdicts, the numbers behind them and a few of its runs (read from the
// outcome's data, as Python reads them) are pinned (values from docs/results/, to the stated
// tolerance), so that a change that flips a verdict or moves a number fails here. The test
// iterates the registry: a reproduction without a golden check fails it. The studies run
// through their library API. Timing claims are machine-dependent: their numbers are checked
// for sense, their verdicts are not pinned (except "within the task's T", which no machine
// misses).
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/baseline.hpp"
#include "tvsolve/experiments/reproductions.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/experiments/table1.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <map>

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

#ifdef TVSOLVE_HAVE_CERES
// The `ceres` row (docs/ceres.md): where solving each sample to convergence
// wins and loses, on the same runs as the paper's rows.
void golden_table1_baseline(const ReproductionOutcome& o) {
  const std::vector<Claim> c = claims_of(o.claims, kBaselineSource);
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
  CHECK(o.data.run({{"label", "NRI"}, {"noise", "zero"}}, {{"dt", 0.01}})
            .number("iterations_per_update") == 0.0);
  CHECK(o.data.run({{"label", kBaselineLabel}, {"noise", "zero"}}, {{"dt", 0.01}})
            .number("iterations_per_update") > 1.0);
}

void golden_puma560_baseline(const ReproductionOutcome& o) {
  const std::vector<Claim> c = claims_of(o.claims, kBaselineSource);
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

void golden_table1(const ReproductionOutcome& o) {
  const std::vector<Claim>& c = o.claims;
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
  REQUIRE(o.data.runs_key == "cells");
  const RunRecord& cell = o.data.run({{"label", "MNI"}, {"noise", "zero"}}, {{"dt", 0.01}});
  CHECK(cell.number("mssre_steady") == Approx(1.549960259).epsilon(1e-8));
  CHECK(cell.number("mssre_well_conditioned") == Approx(2.053037245e-3).epsilon(1e-8));
  CHECK(cell.number("paper_mssre") == 1.054e-3);
  CHECK(cell.trace.size() == static_cast<std::size_t>(cell.summary.samples));
  CHECK(o.status == tvsolve::RunStatus::Completed);
#ifdef TVSOLVE_HAVE_CERES
  golden_table1_baseline(o);
#endif
}

void golden_puma560(const ReproductionOutcome& o) {
  const std::vector<Claim>& c = o.claims;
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
  CHECK(o.data.number("omega_star.position.constant") == Approx(1.73e-1).epsilon(0.01));
  CHECK(o.data.number("omega_star.velocity.constant") == Approx(3.65).epsilon(0.01));
  CHECK(o.data.run({{"level", "velocity"}, {"label", "ZNN"}, {"noise", "constant"}})
            .summary.status == tvsolve::RunStatus::NonFinite);
#ifdef TVSOLVE_HAVE_CERES
  golden_puma560_baseline(o);
#endif
}


void golden_panda_clover(const ReproductionOutcome& o) {
  const std::vector<Claim>& c = o.claims;
  REQUIRE(c.size() == 2);
  check_verdict(c, "mni-tiny-error", Verdict::Confirmed);
  check_verdict(c, "nri-presses", Verdict::Partly);
  check_number(c, "mni-tiny-error", "noise_over_noise_free", 8.602e-4 / 7.639e-4, 2 * kValue);
  check_number(c, "nri-presses", "nri_over_mni", 16.4, 0.01);
  check_number(c, "nri-presses", "z_position", -9.96e-3, 0.01);
  check_number(c, "nri-presses", "z_velocity", -2.70e-2, 0.01);
}

void golden_serial_butterfly(const ReproductionOutcome& o) {
  const std::vector<Claim>& c = o.claims;
  REQUIRE(c.size() == 4);
  check_verdict(c, "dtnsns-as-low-as", Verdict::Partly);
  check_verdict(c, "dtnsns-coincides", Verdict::Confirmed);
  check_verdict(c, "joints-in-range", Verdict::Confirmed);
  check_verdict(c, "others-diverge", Verdict::NotConfirmed);
  check_number(c, "dtnsns-as-low-as", "steady", 1.575e-4, kValue);
  check_number(c, "joints-in-range", "margin", 0.969, 0.01);
  check_number(c, "others-diverge", "smallest", 4.672e-3, kValue);
}

void golden_stewart(const ReproductionOutcome& o) {
  const std::vector<Claim>& c = o.claims;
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
  CHECK(o.data.run({{"experiment", "bias"}, {"injection", "raw"}, {"label", "DTNSNP"}})
            .summary.status == tvsolve::RunStatus::EvaluationFailed);
}

// The zoo on its two matrix-inverse families (docs/results/zoo.md's numbers: the same runs): the
// integral rules' order vanishes on zhang's and is 2 on the random family's; MNI and NSN reject
// the constant noise. Its fold is tests/test_zoo_report.cpp's.
void golden_zoo(const ReproductionOutcome& o) {
  const std::vector<Claim>& c = o.claims;
  REQUIRE(c.size() == 6);
  for (const char* key : {"order-nri", "order-znn", "order-zdt", "constant-noise"})
    check_verdict(c, key, Verdict::Confirmed);
  for (const char* key : {"order-mni", "order-nsn"}) {
    check_verdict(c, key, Verdict::Partly);
    CHECK(std::abs(find_claim(c, key).number("slope.matrix-inverse-zhang")) < 0.1);
    CHECK(find_claim(c, key).number("slope.matrix-inverse-random") == Approx(2.0).margin(0.02));
  }
  CHECK(find_claim(c, "order-zdt").number("slope.matrix-inverse-random") ==
        Approx(3.0).margin(0.02));
  CHECK(find_claim(c, "constant-noise").number("of") == 20);
  // MNI tracks zhang's inverse to round-off (docs/results/zoo.md, "What surprised").
  CHECK(o.data.run({{"part", "cell"}, {"problem", "matrix-inverse-zhang"}, {"label", "MNI"},
                    {"noise", "zero"}},
                   {{"dt", 0.001}})
            .number("mssre") < 1e-13);
}

// The settings each reproduction runs with here: its defaults, but for the zoo a part of it
// (its whole run, a minute and a half, is scripts/reproduce.sh's).
tvsolve::Config golden_settings(const std::string& name) {
  if (name == "zoo")
    return tvsolve::Config().set("problems", "matrix-inverse-zhang,matrix-inverse-random");
  return {};
}

// Each reproduction's golden check, by its name in the registry.
const std::map<std::string, std::function<void(const ReproductionOutcome&)>>& golden_checks() {
  static const std::map<std::string, std::function<void(const ReproductionOutcome&)>> checks = {
      {"table1", golden_table1},
      {"puma560", golden_puma560},
      {"panda-clover", golden_panda_clover},
      {"serial-butterfly", golden_serial_butterfly},
      {"stewart", golden_stewart},
      {"zoo", golden_zoo}};
  return checks;
}

// The verdicts of the conventions tables (docs/results/NAME.md, "Conventions"), by reproduction:
// the claim, the variant, the verdict under it. Those a convention flips are the point.
struct PinnedConvention {
  const char* claim;
  const char* variant;
  Verdict verdict;
};
const std::map<std::string, std::vector<PinnedConvention>>& golden_conventions() {
  static const std::map<std::string, std::vector<PinnedConvention>> pinned = {
      // ZNN's noisy cells need η = 1, MNI's linear-noise O(Δ) the raw injection; the squared
      // injection is too small for ZNN and NRI to "drop to 10⁰"; the window [1, 10) takes in
      // the near-singular episodes, where NRI is not the least accurate.
      {"table1",
       {{"constant-noise", "raw", Verdict::Confirmed},
        {"constant-noise", "squared", Verdict::NotConfirmed},
        {"constant-noise", "znn-eta-1", Verdict::Confirmed},
        {"mni-order-linear-noise", "raw", Verdict::Confirmed},
        {"mni-order-linear-noise", "squared", Verdict::NotConfirmed},
        {"random-noise", "znn-eta-1", Verdict::Confirmed},
        {"random-noise", "raw", Verdict::NotConfirmed},
        {"nri-least-accurate", "window-1-10", Verdict::NotConfirmed},
        {"mni-order-zero-noise", "window-5-10", Verdict::Confirmed}}},
      // Only the squared injection brings MNI under the 3 mm bound, in two of its six runs.
      {"puma560",
       {{"mni-bound", "raw", Verdict::NotConfirmed},
        {"mni-bound", "squared", Verdict::Partly},
        {"nri-znn-fail", "squared", Verdict::Confirmed},
        {"mni-joint-rates", "squared", Verdict::NotConfirmed}}},
      // Raw injection ruins MNI's clover; squared leaves NRI as good as MNI.
      {"panda-clover",
       {{"mni-tiny-error", "raw", Verdict::NotConfirmed},
        {"mni-tiny-error", "squared", Verdict::Confirmed},
        {"nri-presses", "squared", Verdict::NotConfirmed}}},
      // Raw injection makes the others diverge as the seed says, and DTNSNS with them.
      {"serial-butterfly",
       {{"others-diverge", "raw", Verdict::Confirmed},
        {"dtnsns-coincides", "raw", Verdict::NotConfirmed},
        {"joints-in-range", "raw", Verdict::NotConfirmed},
        {"others-diverge", "squared", Verdict::NotConfirmed}}},
      // Raw injection makes NRIP fail as the seed says, and DTNSNP with it; squared lets DTNSNP
      // survive every gap of Fig. 4 and be a hundred times better than the others.
      {"stewart",
       {{"nrip-bias", "raw", Verdict::Confirmed},
        {"dtnsnp-bias", "raw", Verdict::NotConfirmed},
        {"dtnsnp-bias", "squared", Verdict::Confirmed},
        {"dtnsnp-linear-hundredfold", "squared", Verdict::Confirmed},
        {"dtnsnp-linear-order", "squared", Verdict::NotConfirmed}}},
      // Raw injection leaves the rejection as it is; squared makes the disturbance so small
      // that NRI's, ZNN's and ZDT's offset hides under their own error; no reading gives MNI
      // an order on zhang's family.
      {"zoo",
       {{"constant-noise", "raw", Verdict::Confirmed},
        {"constant-noise", "squared", Verdict::Partly},
        {"order-mni", "raw", Verdict::Partly},
        {"order-mni", "squared", Verdict::Partly}}}};
  return pinned;
}

}  // namespace

TEST_CASE("every reproduction of the registry: its claims, their verdicts and numbers",
          "[golden][reproduce][long]") {
  std::size_t checked = 0;
  for (const Reproduction& r : reproductions()) {
    INFO("reproduction " << r.name);
    const auto check = golden_checks().find(r.name);
    REQUIRE(check != golden_checks().end());  // a new reproduction comes with its golden check
    const ReproductionOutcome outcome =
        reproduce(builtin_plugins(), r.name, golden_settings(r.name));
    check->second(outcome);
    // Its conventions table: every paper claim, under the defaults as in the claims table and
    // under each convention that applies; the report carries it.
    const ConventionsTable& t = outcome.conventions;
    const std::vector<Claim> paper = claims_of(outcome.claims, "");
    REQUIRE(t.rows.size() == paper.size());
    REQUIRE(t.keys.size() >= 3);
    CHECK(t.keys[0] == "default");
    CHECK(t.keys[1] == "raw");
    CHECK(t.keys[2] == "squared");
    for (std::size_t i = 0; i < paper.size(); ++i) {
      CHECK(t.rows[i].key == paper[i].key);
      CHECK(t.rows[i].cells.at(0).verdict == paper[i].verdict);
      CHECK(t.rows[i].cells.size() == t.keys.size());
    }
    CHECK_THAT(outcome.report.markdown, Catch::Contains("## Conventions: which reading"));
    const auto pinned = golden_conventions().find(r.name);
    REQUIRE(pinned != golden_conventions().end());
    for (const auto& [claim, variant, verdict] : pinned->second) {
      INFO("claim " << claim << " under " << variant);
      CHECK(to_string(t.cell(claim, variant).verdict) == std::string(to_string(verdict)));
    }
    // Its runs as data, each with its whole trace (what Python's reproduce_NAME gives).
    CHECK_FALSE(outcome.data.runs.empty());
    for (const RunRecord& run : outcome.data.runs)
      CHECK(run.trace.size() == static_cast<std::size_t>(run.summary.samples));
    ++checked;
  }
  CHECK(checked == golden_checks().size());  // and a check goes with its reproduction
}

TEST_CASE("study order: the fitted orders of docs/results/study-order-rotation2x2.md",
          "[golden][study]") {
  OrderStudyOptions o;
  o.run.gains.set("a1", 0.7).set("a2", 0.3);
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
  o.run.gains.set("a1", 0.7).set("a2", 0.3);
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
                                          "serial-butterfly", "stewart", "zoo"});
  CHECK_THROWS_WITH(reproduce(builtin_plugins(), "puma56"),
                    Catch::Contains("unknown reproduction 'puma56' (did you mean 'puma560'?)"));
  CHECK_THROWS_WITH(reproduce(builtin_plugins(), "puma560", tvsolve::Config().set("gain", "1")),
                    Catch::Contains("reproduction 'puma560'") && Catch::Contains("gain"));
  CHECK(find_reproduction("table1").settings.find("gain") != nullptr);
  // Every reproduction takes the rows it runs as LABEL=STEPPER,...; others are refused up front.
  for (const char* bad : {"MNI", "MNI=mni,", "=mni", "MNI=", "MNI=mni=nri"})
    CHECK_THROWS_WITH(
        reproduce(builtin_plugins(), "serial-butterfly", tvsolve::Config().set("methods", bad)),
        Catch::Contains("reproduction 'serial-butterfly'") && Catch::Contains("methods: '") &&
            Catch::Contains("is not LABEL=STEPPER"));
}
