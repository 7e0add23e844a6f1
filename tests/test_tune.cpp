// Gain tuning (include/tvsolve/experiments/tune.hpp): on a problem whose
// optimum is known in closed form the tuner finds it; it never leaves the
// stability region; bad input is refused before any run; runs that fail are
// results, and the best point found is kept.
#include "cli_runner.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/tune.hpp"
#include "tvsolve/linear_problem.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

namespace {

// f(x) = P x − q with constant P (2 x 3, full row rank) and q. For a constant
// problem and a constant disturbance term d the NSN error recursion is
// e_{k+1} = (2 − a1 − a2) e_k − (1 − a1) e_{k−1} (docs/theory.md (2)), from
// e_1 = (1 − a1 − a2) e_0 − d: both roots vanish at (a1, a2) = (1, 1), the
// deadbeat gains, and then e_k = 0 for every k ≥ 2. Since e_0 = −q = (−1, 1)
// and d ∥ (1, 1) are independent, e_2 = e_3 = 0 holds at (1, 1) only: the
// MSSRE over k ≥ 2 has its unique minimum 0 there.
tvsolve::Plugins plugins_with_constant_problem() {
  tvsolve::Plugins plugins = tvsolve::builtin_plugins();
  plugins.problems.add(
      "constant-linear", "P x = q, constant", tvsolve::Schema(),
      [](const tvsolve::Settings&,
         const tvsolve::BackendMaker&) -> std::unique_ptr<tvsolve::Problem> {
        Eigen::MatrixXd P(2, 3);
        P << 2, 1, 0, 0, 1, 3;
        const Eigen::Vector2d q(1, -1);
        return std::make_unique<tvsolve::FunctionLinearProblem>(
            "constant-linear", 2, 3, [P](double) { return P; },
            [q](double) -> Eigen::VectorXd { return q; },
            [](double) { return Eigen::MatrixXd(Eigen::MatrixXd::Zero(2, 3)); },
            [](double) { return Eigen::VectorXd(Eigen::VectorXd::Zero(2)); });
      });
  return plugins;
}

// Δ = 0.1, t ∈ [0, 2), the window from t_2 on; noise ω = 5, so d = (0.5, 0.5).
tvsolve::TuneOptions deadbeat_case(const std::string& stepper) {
  tvsolve::TuneOptions o;
  o.base.problem = "constant-linear";
  o.base.stepper = stepper;
  o.base.noise = {"constant:5"};
  o.base.options.dt = 0.1;
  o.base.options.tf = 2.0;
  o.base.options.window_set = true;
  o.base.options.window = {0.15, 2.0};
  return o;
}

}  // namespace

TEST_CASE("tune finds the deadbeat gains of the NSN error recursion", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  const tvsolve::TuneResult r = tvsolve::tune(plugins, deadbeat_case("nsn"));
  REQUIRE(r.names == std::vector<std::string>{"a1", "a2"});
  INFO("a1 = " << r.gains[0] << ", a2 = " << r.gains[1] << ", " << r.stop_reason);
  CHECK(r.algorithm == "cobyla");  // NSN's constraint, and MSSRE's epigraph
  CHECK(std::abs(r.gains[0] - 1.0) < 1e-5);
  CHECK(std::abs(r.gains[1] - 1.0) < 1e-5);
  CHECK(r.objective < 1e-5 * r.objective_start);
  CHECK(r.start == std::vector<double>{1.0, 0.25});  // the schema's defaults
  CHECK(r.evaluations == static_cast<int>(r.history.size()));
  CHECK(r.runs == r.evaluations);
  CHECK_FALSE(r.every_point_failed);
  // Every point it ran lies inside the stability region.
  for (const tvsolve::TuneEvaluation& e : r.history) {
    CHECK(e.gains[0] > 0.0);
    CHECK(e.gains[1] > 0.0);
    CHECK(2.0 * e.gains[0] + e.gains[1] < 4.0);
  }
}

TEST_CASE("tune: the settling time's minimum is one sample, at the deadbeat gains", "[tune]") {
  // Only e_1 = −e_0 − d can stay above the tolerance (‖e_1‖ ≥ ‖d‖ = 0.71 for any
  // gains), so the settling time is at least t_1 = Δ, approached as e_2 → 0, i.e.
  // at (1, 1); the log-interpolated crossing exceeds Δ by Δ·log(‖e_1‖/tol)/log(‖e_1‖/‖e_2‖).
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("nsn");
  o.objective = tvsolve::TuneObjective::SettlingTime;
  o.settling_tolerance = 1e-3;
  o.algorithm = tvsolve::TuneAlgorithm::Direct;
  o.max_evaluations = 300;
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  INFO("a1 = " << r.gains[0] << ", a2 = " << r.gains[1] << ", settling " << r.objective);
  CHECK(r.objective > 0.1);
  CHECK(r.objective < 0.2);  // the log-interpolated excess falls only as 1/log(1/‖e_2‖)
  CHECK(r.objective < 0.5 * r.objective_start);
  CHECK(std::abs(r.gains[0] - 1.0) < 1e-3);
  CHECK(std::abs(r.gains[1] - 1.0) < 1e-3);
  CHECK(r.objective_text == "settling time to 0.001");
}

TEST_CASE("tune: MNI's optimum here is the open boundary theta -> 1, approached, never run",
          "[tune]") {
  // MNI (a1 = 1): e_k = (1 − ϑ)^{k−1} e_1 with e_1 = −ϑ e_0 − d, so the MSSRE over
  // k ≥ 2 is (1 − ϑ)·√(0.5 + 2ϑ²), decreasing on (0, 1).
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("mni");
  o.algorithm = tvsolve::TuneAlgorithm::Bobyqa;  // bounds only, on the objective itself
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  CHECK(r.algorithm == "bobyqa");
  CHECK(r.gains[0] > 0.999);
  CHECK(r.gains[0] < 1.0);
  const double theta = r.gains[0];
  CHECK(r.objective == Approx((1.0 - theta) * std::sqrt(0.5 + 2.0 * theta * theta)).epsilon(1e-6));
  for (const auto& e : r.history) CHECK(e.gains[0] < 1.0);
}

TEST_CASE("tune: robust tuning takes the worst case over the scenarios", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("mni");
  o.base.noise = {"uniform:0,3"};
  o.robust_noise = {"constant:5", "constant:-5"};
  o.robust_seeds = {1, 2};
  o.max_evaluations = 30;
  const tvsolve::TuneResult robust = tvsolve::tune(plugins, o);
  CHECK(robust.runs == 4L * robust.evaluations);
  CHECK_THAT(robust.objective_text, Catch::Contains("worst case over 4 scenarios"));
  // The robust objective at the tuned gains is the largest of the four single runs.
  double worst = 0.0;
  for (const char* noise : {"constant:5", "constant:-5"})
    for (std::uint64_t seed : {1, 2}) {
      tvsolve::RunSpec spec = o.base;
      spec.noise.push_back(noise);
      spec.seed = seed;
      spec.gains.set("theta", tvsolve::format_number(robust.gains[0]));
      worst = std::max(worst, tvsolve::run(plugins, spec).summary.mssre);
    }
  CHECK(robust.objective == worst);
}

TEST_CASE("tune: the effort weight adds the control effort", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("mni");
  o.max_evaluations = 1;
  const tvsolve::TuneResult plain = tvsolve::tune(plugins, o);
  o.effort_weight = 0.5;
  const tvsolve::TuneResult weighted = tvsolve::tune(plugins, o);
  // Σ‖x_{k+1} − x_k‖ of the start's run, measured here.
  struct Effort final : tvsolve::Observer {
    double sum = 0.0;
    Eigen::VectorXd last;
    void on_sample(const tvsolve::Sample&, const Eigen::VectorXd& x) override {
      if (last.size()) sum += (x - last).norm();
      last = x;
    }
  } effort;
  tvsolve::run(plugins, o.base, {&effort});
  REQUIRE(effort.sum > 0.1);
  CHECK(weighted.objective_start ==
        Approx(plain.objective_start + 0.5 * effort.sum).epsilon(1e-12));
  CHECK_THAT(weighted.objective_text, Catch::Contains("+ 0.5 * control effort"));
}

TEST_CASE("tune: bad input is refused before any run", "[tune][bad-input]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  auto refuses = [&](tvsolve::TuneOptions o, const std::string& message) {
    INFO(message);
    CHECK_THROWS_WITH(tvsolve::tune(plugins, o), Catch::Contains(message));
  };
  tvsolve::TuneOptions o = deadbeat_case("mni");
  o.ranges["theta"] = {0.5, 1.5};
  refuses(o, "range theta = [0.5, 1.5] leaves the stability region of stepper 'mni': theta must "
             "lie in (0, 1)");
  o = deadbeat_case("nsn");
  o.ranges["a1"] = {1.5, 1.9};
  o.ranges["a2"] = {1.0, 2.0};
  refuses(o, "no point of the range a1 in [1.5, 1.9], a2 in [1, 2] satisfies 2*a1 + a2 < 4");
  o = deadbeat_case("nsn");
  o.algorithm = tvsolve::TuneAlgorithm::Bobyqa;
  refuses(o, "bobyqa takes bounds only");
  o = deadbeat_case("nri");
  refuses(o, "stepper 'nri' has no gains to tune");
  o = deadbeat_case("mni");
  o.gains = {"thet"};
  refuses(o, "has no gain 'thet' (did you mean 'theta'?)");
  o = deadbeat_case("ceres");
  o.gains = {"max_num_iterations"};
  refuses(o, "is integer: only real gains can be tuned");
  o = deadbeat_case("mni");
  o.ranges["a1"] = {0.5, 1.0};
  refuses(o, "a range is given for 'a1', which is not tuned");
  o = deadbeat_case("mni");
  o.ranges["theta"] = {0.4, 0.4};
  refuses(o, "is empty");
  o = deadbeat_case("mni");
  o.base.options.dt = 0.0;
  refuses(o, "dt = 0 must be > 0");
  o = deadbeat_case("mni");
  o.max_evaluations = 0;
  refuses(o, "max_evaluations = 0 must be >= 1");
  o = deadbeat_case("nsn");
  o.gains = {"a1"};  // a2 stays at 3.5: 2·a1 < 0.5
  o.base.gains.set("a2", "3.5");
  o.ranges["a1"] = {0.3, 1.0};
  refuses(o, "no point of the range a1 in [0.3, 1] satisfies 2*a1 + a2 < 4");
}

TEST_CASE("tune: one gain of NSN, the other fixed, keeps the constraint", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("nsn");
  o.gains = {"a1"};
  o.base.gains.set("a2", "3");  // then 2·a1 < 1
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  CHECK(r.start_moved);  // the default a1 = 1 is outside: moved onto 2·a1 + 3 < 4
  for (const auto& e : r.history) CHECK(2.0 * e.gains[0] + 3.0 < 4.0);
}

TEST_CASE("tune: when every run fails the best point so far is kept", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("mni");
  o.base.noise = {"linear:1e14,0"};  // beyond the divergence threshold whatever ϑ
  o.base.options.injection = tvsolve::NoiseInjection::Raw;
  o.max_evaluations = 10;
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  CHECK(r.every_point_failed);
  CHECK(r.best().status == tvsolve::RunStatus::Diverged);
  CHECK_THAT(r.best().failure, Catch::Contains("diverged (linear:1e14,0, seed 1)"));
  CHECK(r.gains.size() == 1);
  CHECK(r.objective >= tvsolve::kFailedRunScore);
  CHECK(r.objective < 2.0 * tvsolve::kFailedRunScore);
}

TEST_CASE("tune: an interrupt stops the search with what it has", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("mni");
  std::atomic<bool> stop{true};
  o.base.options.interrupt = &stop;
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  CHECK(r.stop_reason == "interrupted");
  CHECK(r.evaluations == 1);
}

TEST_CASE("tune: the JSON holds the keys the issue names", "[tune]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  const std::string json = tvsolve::tune_json(tvsolve::tune(plugins, deadbeat_case("mni")));
  for (const char* key : {"\"gains\": {\"theta\": ", "\"objective_start\": ", "\"objective\": ",
                          "\"evaluations\": ", "\"history\": ["})
    CHECK_THAT(json, Catch::Contains(key));
}

TEST_CASE("tvsolve tune: the issue's command, its JSON and its plot", "[tune][cli]") {
  using tvsolve_test::run_cli;
  const auto out = run_cli("tune --problem paper-linear --stepper mni --dt 0.01 --tf 4 "
                           "--window 1,4 --noise uniform:200,2 --json tune_cli.json "
                           "--history tune_cli.csv");
  REQUIRE(out.code == 0);
  CHECK_THAT(out.text, Catch::Contains("start   theta = 0.25") &&
                           Catch::Contains("better than the start by"));
  std::ifstream in("tune_cli.json");
  std::stringstream json;
  json << in.rdbuf();
  CHECK_THAT(json.str(), Catch::Contains("\"gains\": {\"theta\": ") &&
                             Catch::Contains("\"objective_start\": 0.0556669"));
  std::ifstream history("tune_cli.csv");
  std::string header;
  std::getline(history, header);
  CHECK(header == "evaluation,objective,best,theta,failed");
  std::remove("tune_cli.json");
  std::remove("tune_cli.csv");

  const auto bad = run_cli("tune --stepper mni --range theta=0.5,1.5");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text, Catch::Contains("leaves the stability region"));
  const auto diverged = run_cli("tune --stepper mni --injection raw --noise linear:1e14,0 --tf 1 "
                                "--max-evaluations 5 --json tune_failed.json");
  CHECK(diverged.code == 3);
  CHECK_THAT(diverged.text, Catch::Contains("points evaluated failed") &&
                                Catch::Contains("kept the best found"));
  std::ifstream failed("tune_failed.json");
  CHECK(failed.good());
  std::remove("tune_failed.json");
}

// Issue 23, item 14: under noise uniform:200,2 with xtol 0, COBYLA's model breaks down in
// rounding and asks for theta = NaN; that probe was projected onto the region, found no point
// there, and the whole tune ended "the constraints have no common point" (exit 2) after all its
// runs. A non-finite probe is a stop from rounding: the best point found is kept and reported.
TEST_CASE("tvsolve tune: a non-finite probe of the search stops it and keeps the best point",
          "[tune][cli][hard-input]") {
  const std::string json = "tune_non_finite_probe.json";
  std::remove(json.c_str());
  const auto out = tvsolve_test::run_cli(
      "tune --problem paper-linear --stepper mni --dt .01 --tf 2 --noise uniform:200,2 --xtol 0 "
      "--max-evaluations 2000 --json " + json);
  INFO(out.text);
  CHECK(out.code == 0);
  CHECK_THAT(out.text, !Catch::Contains("no common point") &&
                           Catch::Contains("stopped: rounding errors limited the progress (the "
                                           "search asked for a non-finite point)") &&
                           Catch::Contains("better than the start by"));
  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains("\"stop_reason\": \"rounding errors limited") &&
                             Catch::Contains("\"every_point_failed\": false") &&
                             !Catch::Contains("nan"));
  std::remove(json.c_str());
}

#ifdef TVSOLVE_HAVE_CERES
#include "tvsolve/autodiff.hpp"

namespace {
// x' tracks sin t, until its functor returns NaN after t = 0.5.
struct TurnsNaN {
  template <class T>
  bool operator()(const T* x, const T& t, T* f) const {
    using std::sin;
    f[0] = x[0] - sin(t);
    if (t > 0.5) f[0] = f[0] * std::numeric_limits<double>::quiet_NaN();
    return true;
  }
};
}  // namespace

TEST_CASE("tune: a functor that returns NaN fails every run with its status", "[tune][autodiff]") {
  tvsolve::Plugins plugins = tvsolve::builtin_plugins();
  plugins.problems.add("turns-nan", "NaN after t = 0.5", tvsolve::Schema(),
                       [](const tvsolve::Settings&, const tvsolve::BackendMaker&) {
                         return tvsolve::autodiff_problem<1, 1>("turns-nan", TurnsNaN{});
                       });
  tvsolve::TuneOptions o;
  o.base.problem = "turns-nan";
  o.base.stepper = "znn";
  o.base.options.tf = 1.0;
  o.max_evaluations = 5;
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  CHECK(r.every_point_failed);
  CHECK(r.best().status == tvsolve::RunStatus::NonFinite);
  // 52 of the 100 samples measured (the last one NaN): 2 − 0.52 = 1.48.
  for (const auto& e : r.history) CHECK(e.objective == Approx(tvsolve::kFailedRunScore * 1.48));
}
#endif

TEST_CASE("tune reports each call of the objective against its bound", "[tune][progress]") {
  const tvsolve::Plugins plugins = plugins_with_constant_problem();
  tvsolve::TuneOptions o = deadbeat_case("nsn");
  o.max_evaluations = 30;
  std::vector<std::pair<long, long>> seen;
  o.progress = [&seen](long done, long total) { seen.emplace_back(done, total); };
  const tvsolve::TuneResult r = tvsolve::tune(plugins, o);
  // One call for the start and one per optimizer call, counted up by one, within the bound.
  REQUIRE(static_cast<int>(seen.size()) == r.optimizer_calls + 1);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    CHECK(seen[i].first == static_cast<long>(i + 1));
    CHECK(seen[i].second == o.max_evaluations + 1);
  }
  // The callback changes nothing in the search.
  o.progress = nullptr;
  CHECK(tvsolve::tune(plugins, o).gains == r.gains);
}

TEST_CASE("tune: the gains tuned by default are told from the steppers' schemas",
          "[tune][schema]") {
  const std::string builtin = tvsolve::default_tuned_gains_text(tvsolve::builtin_plugins());
  CHECK_THAT(builtin, Catch::Contains("theta for mni") && Catch::Contains("a1 and a2 for nsn") &&
                          Catch::Contains("eta for zdt and znn"));
  CHECK_THAT(builtin, !Catch::Contains("nri"));  // no gain of its own
  // A user's rule joins the steppers that tune the same gains, or makes a group of its own.
  tvsolve::Plugins plugins = tvsolve::builtin_plugins();
  auto none = [](const tvsolve::Settings&,
                 const tvsolve::BackendMaker&) -> std::unique_ptr<tvsolve::Stepper> {
    return nullptr;  // never made: only the schema is read
  };
  plugins.steppers.add("my-euler", "a user's ZNN", tvsolve::Schema().gain("eta", 0.5, "gain"),
                       none);
  plugins.steppers.add("my-pid", "three gains",
                       tvsolve::Schema()
                           .gain("kp", 1, "p")
                           .real("fixed", 1, "not tuned")
                           .gain("ki", 0.1, "i")
                           .gain("kd", 0.01, "d"),
                       none);
  const std::string text = tvsolve::default_tuned_gains_text(plugins);
  CHECK_THAT(text, Catch::Contains("eta for my-euler, zdt and znn") &&
                       Catch::Contains("kp, ki and kd for my-pid") && !Catch::Contains("fixed"));
  // `tvsolve tune --help` says it, from the same function.
  const auto help = tvsolve_test::run_cli("tune --help");
  CHECK_THAT(help.text, Catch::Contains("(default: " + builtin + ")"));
}

TEST_CASE("tune: its own settings are one schema, read into TuneOptions", "[tune][schema]") {
  const tvsolve::Schema& schema = tvsolve::tune_settings().schema();
  tvsolve::Config given;
  given.set("objective", "settling").set("max-evaluations", "7").set("xtol", "0.5");
  schema.check(given, "tune");
  const tvsolve::TuneOptions o = tvsolve::tune_settings().read(tvsolve::Settings(schema, given));
  CHECK(o.objective == tvsolve::TuneObjective::SettlingTime);
  CHECK(o.max_evaluations == 7);
  CHECK(o.xtol_rel == 0.5);
  CHECK(o.algorithm == tvsolve::TuneAlgorithm::Auto);  // the struct's default
  CHECK(o.settling_tolerance == tvsolve::TuneOptions{}.settling_tolerance);
  // Every setting is a flag of `tvsolve tune`, and a bad value is one line, exit 2.
  const auto help = tvsolve_test::run_cli("tune --help");
  for (const tvsolve::Setting& s : schema.settings())
    CHECK_THAT(help.text, Catch::Contains("--" + s.key));
  const auto bad = tvsolve_test::run_cli("tune --stepper mni --objective fast");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text, Catch::Contains("objective") && Catch::Contains("mssre"));
  CHECK(std::count(bad.text.begin(), bad.text.end(), '\n') == 1);
}
