// TOML experiment files: the issue's example, exact round trips through
// experiment_to_toml, and errors that name the place and the nearest key.
#include "tvsolve/builtin.hpp"
#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace {

using tvsolve::Experiment;
using tvsolve::parse_experiment;

Experiment parse(const std::string& text) {
  return parse_experiment(text, "e.toml", tvsolve::builtin_plugins());
}

// Every field of two experiments, compared exactly.
void check_same(const Experiment& a, const Experiment& b) {
  CHECK(a.spec.problem == b.spec.problem);
  CHECK(a.spec.stepper == b.spec.stepper);
  CHECK(a.spec.backend == b.spec.backend);
  CHECK(a.spec.problem_settings.entries() == b.spec.problem_settings.entries());
  CHECK(a.spec.gains.entries() == b.spec.gains.entries());
  CHECK(a.spec.backend_settings.entries() == b.spec.backend_settings.entries());
  CHECK(a.spec.noise == b.spec.noise);
  CHECK(a.spec.seed == b.spec.seed);
  CHECK(a.spec.x0 == b.spec.x0);
  const auto& o = a.spec.options;
  const auto& p = b.spec.options;
  CHECK(o.dt == p.dt);
  CHECK(o.t0 == p.t0);
  CHECK(o.tf == p.tf);
  CHECK(o.window_set == p.window_set);
  CHECK(o.window.t_begin == p.window.t_begin);
  CHECK(o.window.t_end == p.window.t_end);
  CHECK(o.injection == p.injection);
  CHECK(a.outputs.trace == b.outputs.trace);
  CHECK(a.outputs.trace_state == b.outputs.trace_state);
  CHECK(a.outputs.json == b.outputs.json);
  CHECK(a.outputs.plot == b.outputs.plot);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the issue's TOML example reads as the run it describes", "[toml]") {
  const Experiment e = parse(R"(problem = "paper-linear"
stepper = "mni"
backend = "cod"
dt = 0.01
tf = 10.0
window = [1.0, 4.0]
noise = ["constant:200"]
trace = "mni.csv"
[gains]
theta = 0.25
[settings]
m = 10
n = 11
)");
  CHECK(e.spec.problem == "paper-linear");
  CHECK(e.spec.stepper == "mni");
  CHECK(e.spec.backend == "cod");
  CHECK(e.spec.options.dt == 0.01);
  CHECK(e.spec.options.t0 == 0.0);
  CHECK(e.spec.options.tf == 10.0);
  CHECK(e.spec.options.window_set);
  CHECK(e.spec.options.window.t_begin == 1.0);
  CHECK(e.spec.options.window.t_end == 4.0);
  CHECK(e.spec.noise == std::vector<std::string>{"constant:200"});
  CHECK(e.outputs.trace == "mni.csv");
  CHECK(e.spec.gains.entries() == std::map<std::string, std::string>{{"theta", "0.25"}});
  CHECK(e.spec.problem_settings.entries() ==
        std::map<std::string, std::string>{{"m", "10"}, {"n", "11"}});
  CHECK_NOTHROW(tvsolve::make_run(tvsolve::builtin_plugins(), e.spec));
}

TEST_CASE("experiment_to_toml reads back to the same experiment, exactly", "[toml]") {
  Experiment e;
  e.spec.problem = "puma560-tricuspid";
  e.spec.problem_settings.set("q0", "0.1,-0.2,0.30000000000000004,0,1e-300,3")
      .set("timing", "linear")
      .set("scale", 1.0 / 3.0);
  e.spec.stepper = "nsn";
  e.spec.gains.set("a1", 0.7).set("a2", "0.3");
  e.spec.backend = "dls";
  e.spec.backend_settings.set("damping", 1e-7);
  e.spec.noise = {"constant:200", "uniform:0,1", "linear:1e-3,-2"};
  e.spec.seed = 9223372036854775807ULL;
  e.spec.options.dt = 0.1 + 0.2;
  e.spec.options.t0 = -1.5;
  e.spec.options.tf = 20;
  e.spec.options.window_set = true;
  e.spec.options.window = {1.0 / 7.0, 19};
  e.spec.options.injection = tvsolve::NoiseInjection::Raw;
  e.spec.x0 = {0.1, 2, -3e-17, 4, 5, 6};
  e.outputs = {"dir with \"quotes\"\\and\ttab.csv", true, "s.json", "f.svg"};
  const std::string text = tvsolve::experiment_to_toml(e, tvsolve::builtin_plugins());
  INFO(text);
  const Experiment back = parse(text);
  // Settings come back as the shortest exact text, which need not be the text given.
  CHECK(back.spec.problem_settings.get_doubles("q0") == e.spec.problem_settings.get_doubles("q0"));
  CHECK(back.spec.problem_settings.get_double("scale", 0) == 1.0 / 3.0);
  CHECK(back.spec.gains.get_double("a2", 0) == 0.3);
  e.spec.problem_settings = back.spec.problem_settings;
  e.spec.gains = back.spec.gains;
  check_same(e, back);
  // The settings left at their defaults are written as comments, so that a reader sees them.
  CHECK_THAT(text, Catch::Contains("# T = 5.0  # duration of the path (s)"));
  // And the text is a fixed point.
  CHECK(tvsolve::experiment_to_toml(back, tvsolve::builtin_plugins()) == text);
}

// Fuzz findings: a typed setting is held in one canonical text (a real given as a TOML
// integer beyond 2^53, an integer given as text), or the file experiment_to_toml writes
// would read back as other text.
TEST_CASE("a typed setting reads back as the same text, however it was given", "[toml]") {
  const Experiment e = parse(
      "problem = \"paper-linear\"\nstepper = \"nsn\"\nbackend = \"dls\"\n"
      "[settings]\nn = \"05\"\nm = 0x4\n"
      "[gains]\naccumulator_limit = 52222222222222221\n");
  CHECK(e.spec.gains.get_string("accumulator_limit", "") == "5.222222222222222e+16");
  CHECK(e.spec.problem_settings.get_string("n", "") == "5");
  CHECK(e.spec.problem_settings.get_string("m", "") == "4");
  const std::string text = tvsolve::experiment_to_toml(e, tvsolve::builtin_plugins());
  INFO(text);
  check_same(e, parse(text));
}

TEST_CASE("an empty file is the default run", "[toml]") {
  check_same(parse(""), Experiment{});
  CHECK(parse("noise = \"zero\"").spec.noise == std::vector<std::string>{"zero"});
  CHECK(parse("tf = 3").spec.options.tf == 3.0);  // an integer where a number is expected
}

TEST_CASE("a bad experiment file is one line naming the place and what is wrong", "[toml]") {
  for (const auto& [text, message] : std::initializer_list<std::pair<const char*, const char*>>{
           {"stepr = \"mni\"", "e.toml:1:1: unknown key 'stepr' (did you mean 'stepper'?)"},
           {"dt = 0.01\ntheta = 0.2",
            "e.toml:2:1: unknown key 'theta' ('theta' is a setting of stepper 'mni': put it under "
            "[gains])"},
           {"m = 4", "put it under [settings]"},
           {"trace = \"\"", "e.toml:1:9: trace: the path is empty"},
           {"dt = \"x\"", "e.toml:1:6: dt: expected a number, got text"},
           {"problem = \"paper-lin\"",
            "e.toml:1:11: unknown problem 'paper-lin' (did you mean 'paper-linear'?)"},
           {"[gains]\nthetaa = 0.1",
            "e.toml:2:1: [gains] stepper 'mni' has no setting 'thetaa' (did you mean 'theta'?)"},
           {"[gains]\ntheta = 1.5",
            "e.toml:2:9: [gains] stepper 'mni': theta = 1.5 is outside (0, 1)"},
           {"[settings]\nm = 2.5", "[settings] problem 'paper-linear': m"},
           {"window = [1]", "window: expected T0,T1, got 1 numbers"},
           {"seed = -1", "seed: expected an integer >= 0, got -1"},
           {"noise = [1]", "noise: expected text in quotes, got an integer"},
           {"trace-state = 1", "trace-state: expected true or false"},
           {"injection = \"rw\"", "noise injection 'rw' is unknown"},
           {"gains = 3", "gains: expected a table [gains]"},
           // A number wrong whatever the others are, at its place.
           {"dt = nan", "e.toml:1:6: dt: dt = nan must be > 0"},
           {"dt = 0", "e.toml:1:6: dt: dt = 0 must be > 0"},
           {"dt = 0.01\ntf = inf", "e.toml:2:6: tf: tf = inf must be finite"},
           {"window = [5, 4]", "e.toml:1:10: window: window [5, 4) is empty"},
           {"divergence-threshold = 0",
            "e.toml:1:24: divergence-threshold: divergence-threshold = 0 must be > 0"},
           {"noise = [\"\"]", "e.toml:1:10: noise: unknown noise ''"},
           {"noise = [\"zero\", \"uniform:1\"]", "e.toml:1:18: noise: noise 'uniform:1'"},
           {"noise = \"bogus:1\"", "e.toml:1:9: noise: unknown noise 'bogus'"},
           {"stepper = \"nsn\"\n[gains]\na1 = 1.9\na2 = 1",
            "e.toml:3:6: [gains] stepper 'nsn': a1 = 1.9, a2 = 1 is outside the stable region"},
           {"dt = 0.01\ndt = 0.02", "e.toml:2:"},
           {"x = ", "e.toml:1:"}}) {
    INFO(text);
    const std::string error = error_of(text);
    CHECK_THAT(error, Catch::Contains(message));
    CHECK(error.find('\n') == std::string::npos);
  }
}

TEST_CASE("the rules across values judge the run the flags complete", "[toml]") {
  const auto& plugins = tvsolve::builtin_plugins();
  using tvsolve::parse_experiment_run;
  const auto error_of_run = [&](const std::string& text) -> std::string {
    try {
      parse_experiment_run(text, "e.toml", plugins);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  // A rule across values, at the value whose leaving out satisfies it (the later one when
  // either would).
  CHECK(error_of_run("t0 = 5\ntf = 1") == "e.toml:2:6: tf = 1 must be greater than t0 = 5");
  CHECK(error_of_run("tf = 1\nt0 = 5") == "e.toml:2:6: tf = 1 must be greater than t0 = 5");
  CHECK_THAT(error_of_run("tf = 1\nwindow = [2, 3]"),
             Catch::StartsWith("e.toml:2:10: window [2, 3) holds no sample"));
  CHECK_THAT(error_of_run("x0 = [1, 2]"),
             Catch::StartsWith("e.toml:1:6: x0 has 2 values, problem 'paper-linear"));
  // The codec alone reads what is not a run (a description to complete elsewhere).
  CHECK(parse("t0 = 5\ntf = 1").spec.options.t0 == 5.0);
  const auto tf = [](double value) {
    return [value](Experiment e) {
      e.spec.options.tf = value;
      return e;
    };
  };
  // A file the flags complete runs: t0 = 20 past the default tf, with tf = 30 from a flag.
  CHECK(parse_experiment_run("t0 = 20", "e.toml", plugins, tf(30)).spec.options.tf == 30.0);
  CHECK_THROWS_WITH(parse_experiment_run("t0 = 20", "e.toml", plugins),
                    "e.toml:1:6: tf = 10 must be greater than t0 = 20");
  // Broken by the completion alone: not the file's doing, so no place in it.
  CHECK_THROWS_WITH(parse_experiment_run("dt = 0.01", "e.toml", plugins, tf(-1)),
                    "tf = -1 must be greater than t0 = 0");
  // An x0 of the problem's size, from the file, is read; one that is not is placed.
  CHECK(parse_experiment_run("problem = \"rotation2x2\"\nx0 = [1, 2]", "e.toml", plugins)
            .spec.x0.size() == 2);
  CHECK_THROWS_WITH(parse_experiment_run("problem = \"rotation2x2\"\nx0 = [1, 2, 3]", "e.toml",
                                         plugins),
                    Catch::StartsWith("e.toml:2:6: x0 has 3 values, problem 'rotation2x2"));
}

TEST_CASE("a missing experiment file is an error naming it", "[toml]") {
  CHECK_THROWS_WITH(tvsolve::read_experiment_file("no/such.toml", tvsolve::builtin_plugins()),
                    "cannot read experiment file 'no/such.toml': No such file or directory");
  // A folder is no experiment (it read as the defaults), nor is a device that never ends.
  CHECK_THROWS_WITH(tvsolve::read_experiment_file(".", tvsolve::builtin_plugins()),
                    "cannot read experiment file '.': it is a directory");
  CHECK_THROWS_WITH(tvsolve::read_experiment_file("/dev/zero", tvsolve::builtin_plugins()),
                    "cannot read experiment file '/dev/zero': it is a device");
}

TEST_CASE("a rule across a table's settings is judged on the table's values, not defaults",
          "[toml]") {
  // 2·1.9 + 0.1 < 4: inside NSN's stable region, though a1 = 1.9 beside a2's default is not.
  const Experiment e = parse("stepper = \"nsn\"\n[gains]\na1 = 1.9\na2 = 0.1");
  CHECK(e.spec.gains.get_string("a1", "") == "1.9");
}

#endif  // TVSOLVE_HAVE_TOML
