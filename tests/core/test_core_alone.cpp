// The core on its own: schemas and settings, the plugin set, the run
// description, and the driver with the rules on a backend and a problem that
// the test itself provides (no plugin layer is linked into this executable).
#include "core_plugins.hpp"

#include "tvsolve/run_spec.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve;
using tvsolve_core_test::core_plugins;

TEST_CASE("core: a schema refuses unknown keys with the nearest one, and bad values", "[core][schema]") {
  const Schema schema = Schema()
                            .real("damping", 0.1, "", Range::at_least(0.0))
                            .integer("m", 3, "", Range::closed(1, 10))
                            .choice("kind", "well", {"well", "laplacian"}, "");
  CHECK_NOTHROW(schema.check(Config().set("damping", 0.5).set("m", 4), "backend 'x'"));
  CHECK_THROWS_WITH(schema.check(Config().set("dampng", 0.5), "backend 'x'"),
                    Catch::Contains("backend 'x' has no setting 'dampng' (did you mean 'damping'?)"));
  CHECK_THROWS_WITH(schema.check(Config().set("damping", -1.0), "b"),
                    Catch::Contains("damping = -1 is outside [0, inf)"));
  CHECK_THROWS_WITH(schema.check(Config().set("m", "2.5"), "b"), Catch::Contains("not an integer"));
  CHECK_THROWS_WITH(schema.check(Config().set("m", "99999999999999999999"), "b"),
                    Catch::Contains("out of the range of a 64-bit integer"));
  CHECK_THROWS_WITH(schema.check(Config().set("m", "11"), "b"), Catch::Contains("m = 11 is outside [1, 10]"));
  CHECK_THROWS_WITH(schema.check(Config().set("kind", "lapalcian"), "b"),
                    Catch::Contains("did you mean 'laplacian'?"));
  const Settings s(schema, Config().set("m", 7));
  CHECK(s.integer("m") == 7);
  CHECK(s.real("damping") == 0.1);  // the default
  CHECK(s.text("kind") == "well");
  CHECK_FALSE(s.given("damping"));
  CHECK_THROWS_AS(s.real("m"), std::logic_error);  // read as another type than declared
}

TEST_CASE("core: numbers are read strictly", "[core][config]") {
  CHECK(parse_double(" 2.5 ", "x") == 2.5);
  CHECK_THROWS_WITH(parse_double("", "x"), Catch::Contains("x: expected a number, got nothing"));
  CHECK_THROWS_WITH(parse_double(" ", "x"), Catch::Contains("got nothing"));
  CHECK_THROWS_WITH(parse_double("2.5abc", "x"), Catch::Contains("'2.5abc' is not a number"));
  CHECK_THROWS_WITH(parse_double("1e999", "x"), Catch::Contains("too large"));
  CHECK_THROWS_WITH(parse_double("nan", "x"), Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(parse_doubles("1,2,", "w"), Catch::Contains("w (entry 3): expected a number"));
  CHECK_THROWS_WITH(parse_doubles("1,,2", "w"), Catch::Contains("entry 2"));
  CHECK(parse_integer("12", "n") == 12);
  CHECK(parse_integer("1e3", "n") == 1000);
  CHECK(format_number(0.1) == "0.1");
  CHECK(std::stod(format_number(1.0 / 3.0)) == 1.0 / 3.0);  // round trip
  CHECK(format_number(1.0 / 3.0).size() == 18);               // and no longer than needed
}

TEST_CASE("core: the rules run through the driver on a user backend and problem", "[core][simulate]") {
  const Plugins& plugins = core_plugins();
  for (const std::string name : {"nri", "znn", "zdt", "mni", "nsn"}) {
    INFO(name);
    RunSpec spec;
    spec.problem = "test-2x3";
    spec.stepper = name;
    spec.backend = "test-cod";
    spec.options.dt = 0.01;
    spec.options.tf = 2.0;
    spec.noise = {"constant:5"};
    const Result r = run(plugins, spec);
    CHECK(r.summary.status == RunStatus::Completed);
    CHECK(r.summary.backend == "test-cod");
    CHECK(r.summary.samples == 200);
    CHECK(r.trace.size() == 200);
    // The integral rules leave no steady-state error under constant noise; the others an O(Δ) one.
    if (name == "mni" || name == "nsn") CHECK(r.summary.mssre < 1e-3);
    else CHECK(r.summary.mssre > 1e-3);
  }
}

TEST_CASE("core: every key of a run finds its plugin, or the run is refused before it starts",
          "[core][run]") {
  const Plugins& plugins = core_plugins();
  RunSpec spec;
  spec.problem = "test-2x3";
  spec.backend = "test-cod";
  spec.stepper = "nsn";
  assign_settings(plugins, spec, Config().set("a1", 0.7).set("a2", 0.3));
  CHECK(spec.gains.get_double("a1", 0) == 0.7);
  CHECK_THROWS_WITH(assign_settings(plugins, spec, Config().set("a3", 1.0)),
                    Catch::Contains("setting 'a3' belongs to none of problem 'test-2x3', stepper 'nsn'"));
  spec.gains = Config().set("a1", 1.9).set("a2", 0.5);  // each in its range, 2 a1 + a2 > 4
  CHECK_THROWS_WITH(make_run(plugins, spec), Catch::Contains("outside the stable region"));
  spec.gains = Config();
  spec.options.window_set = true;
  spec.options.window = Window{20.0, 30.0};
  CHECK_THROWS_WITH(make_run(plugins, spec), Catch::Contains("holds no sample"));
  spec.options.window_set = false;
  spec.noise = {"pink:1"};
  CHECK_THROWS_WITH(make_run(plugins, spec), Catch::Contains("unknown noise 'pink'"));
}

TEST_CASE("core: a problem that fails to evaluate stops the run with its reason", "[core][simulate]") {
  // A problem that cannot be evaluated from t = 0.5 on.
  class Failing final : public Problem {
   public:
    std::string name() const override { return "failing"; }
    int rows() const override { return 1; }
    int cols() const override { return 1; }
    void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest&,
                  Evaluation& out) const override {
      out.f[0] = x[0] - std::sin(t);
      out.J_f_x(0, 0) = 1.0;
      if (t >= 0.5) out.fail("no value past t = 0.5");
    }
  } problem;
  Nri nri(std::make_unique<tvsolve_core_test::TestBackend>());
  const Result r = simulate(problem, nri, *make_zero_disturbance(), Eigen::VectorXd::Zero(1),
                            SimulateOptions{});
  CHECK(r.summary.status == RunStatus::EvaluationFailed);
  CHECK_THAT(r.summary.message, Catch::Contains("failing: no value past t = 0.5"));
  CHECK(r.summary.samples == 51);  // t = 0 … 0.5, the last measured before the stop
  CHECK(r.trace.back().t == Approx(0.5));
}

TEST_CASE("core: a raised interrupt stops the run before its next sample", "[core][simulate]") {
  const auto problem = tvsolve_core_test::test_problem();
  Mni mni(std::make_unique<tvsolve_core_test::TestBackend>());
  std::atomic<bool> stop{true};
  SimulateOptions o;
  o.interrupt = &stop;
  const Result r = simulate(*problem, mni, *make_zero_disturbance(), Eigen::VectorXd::Zero(3), o);
  CHECK(r.summary.status == RunStatus::Interrupted);
  CHECK(r.summary.samples == 0);
}
