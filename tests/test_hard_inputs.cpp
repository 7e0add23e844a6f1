// Every hard input of the tool, a test of its message and exit code: names,
// numbers, sizes, spans and windows, paths, gains at and past the stability
// boundaries, settings. Each is refused before any work with one line naming
// the field and what is allowed, exit code 2, and no output file. Then the
// numerical trouble a run can meet ends in its documented status with the
// samples so far kept — never a crash, never a silent garbage result.
#include "cli_process.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/steppers/rules.hpp"
#include "tvsolve/work_budget.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <sys/stat.h>

namespace {

using tvsolve_test::read_text;
using tvsolve_test::run_cli_process;
using tvsolve_test::ScratchFolder;

struct Refused {
  std::vector<std::string> args;
  std::string message;
};

// Runs each case with --trace into `out` (unless it names its own) and checks
// exit code 2, one line naming what is wrong, and no file written into `out`.
void check_refused(const std::vector<Refused>& cases, const ScratchFolder& out) {
  ScratchFolder logs;
  for (const Refused& c : cases) {
    std::vector<std::string> args = c.args;
    const bool run = args[0] == "run";
    if (run && std::find(args.begin(), args.end(), "--trace") == args.end()) {
      args.push_back("--trace");
      args.push_back(out / "trace.csv");
    }
    std::string shown;
    for (const auto& a : args) shown += " " + a;
    INFO("tvsolve" << shown);
    const auto f = run_cli_process(args, logs / "out.txt");
    CHECK(f.code == 2);
    CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: ") && Catch::Contains(c.message));
    CHECK(std::count(f.text.begin(), f.text.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(out / "trace.csv"));
  }
}

bool only(const ScratchFolder& dir, std::vector<std::string> expected) {
  std::vector<std::string> names = dir.names();
  std::sort(names.begin(), names.end());
  std::sort(expected.begin(), expected.end());
  return names == expected;
}

}  // namespace

TEST_CASE("hard input: names of plugins, settings and flags", "[cli][bad-input][hard-input]") {
  ScratchFolder out;
  check_refused(
      {{{"run", "--problem", "foo"}, "unknown problem 'foo' (known: "},
       {{"run", "--problem", "rotation2x"},
        "unknown problem 'rotation2x' (did you mean 'rotation2x2'?)"},
       {{"run", "--stepper", "mnii"}, "unknown stepper 'mnii' (did you mean 'mni'?)"},
       {{"run", "--backend", "codd"}, "unknown backend 'codd' (did you mean 'cod'?)"},
       {{"run", "--noise", "gausian:0,1"}, "unknown noise 'gausian' (did you mean 'gaussian'?)"},
       {{"run", "--injection", "sideways"},
        "noise injection 'sideways' is unknown (known: scaled, raw, squared)"},
       {{"run", "--set", "thta=0.3"},
        "setting 'thta' belongs to none of problem 'paper-linear', "
        "stepper 'mni' and backend 'cod' (did you mean 'theta'?)"},
       {{"run", "--stepper", "znn", "--theta", "0.3"}, "('theta' is a setting of stepper 'mni')"},
       {{"run", "--set", "theta=0.1", "--theta", "0.2"}, "setting 'theta' is given twice"},
       {{"run", "--set", "theta=0.1", "--set", "theta=0.1"}, "setting 'theta' is given twice"},
       {{"run", "--set", "theta"}, "--set 'theta': expected KEY=VALUE"},
       {{"run", "--set", "=1"}, "--set '=1': expected KEY=VALUE"},
       {{"run", "--bogus"}, "The following argument was not expected: --bogus"},
       {{"run", "--problem", "stewart-cylinder", "--orientation", "sideways"},
        "orientation = 'sideways' is not one of held, free"},
       {{"frobnicate"}, "A subcommand is required"}},
      out);
}

TEST_CASE("hard input: numbers — NaN, inf, 0, negative, out of range, trailing garbage, blank",
          "[cli][bad-input][hard-input]") {
  ScratchFolder out;
  check_refused(
      {{{"run", "--dt", "nan"}, "--dt: 'nan' is not a finite number"},
       {{"run", "--dt", "inf"}, "--dt: 'inf' is not a finite number"},
       {{"run", "--dt", "-inf"}, "--dt: '-inf' is not a finite number"},
       {{"run", "--dt", "1e400"}, "--dt: '1e400' is too large for a double"},
       {{"run", "--dt", "0.01x"}, "--dt: '0.01x' is not a number"},
       {{"run", "--dt", " "}, "--dt: expected a number, got nothing"},
       {{"run", "--dt", "0"}, "dt = 0 must be > 0"},
       {{"run", "--dt", "-0.01"}, "dt = -0.01 must be > 0"},
       {{"run", "--tf", "1e999"}, "--tf: '1e999' is too large for a double"},
       {{"run", "--t0", "nan"}, "--t0: 'nan' is not a finite number"},
       {{"run", "--theta", "nan"}, "stepper 'mni': theta: 'nan' is not a finite number"},
       {{"run", "--theta", "0.25abc"}, "theta: '0.25abc' is not a number"},
       {{"run", "--theta", ""}, "theta: expected a number, got nothing"},
       {{"run", "--seed", "-1"}, "--seed: '-1' is not a count (an integer >= 0)"},
       {{"run", "--seed", "1e3"}, "--seed: '1e3' is not a count (an integer >= 0)"},
       {{"run", "--seed", "18446744073709551616"}, "is more than 18446744073709551615"},
       {{"run", "--m", "2.5"}, "problem 'paper-linear': m: '2.5' is not an integer"},
       {{"run", "--m", "1e30"}, "m: '1e30' is out of the range of a 64-bit integer"},
       {{"run", "--m", "99999999999999999999"},
        "m: '99999999999999999999' is out of the range of a 64-bit integer"},
       {{"run", "--m", "-3"}, "problem 'paper-linear': m = -3 is outside [1, 1e+06]"},
       {{"run", "--m", "10junk"}, "m: '10junk' is not a number"},
       {{"run", "--noise", "constant:"},
        "noise 'constant:' (entry 1): expected a number, got nothing"},
       {{"run", "--noise", "uniform: ,1"},
        "noise 'uniform: ,1' (entry 1): expected a number, got nothing"},
       {{"run", "--noise", "uniform:0,1,"},
        "noise 'uniform:0,1,' (entry 3): expected a number, got nothing"},
       {{"run", "--noise", "constant:1,2"}, "constant takes 1 value(s), got 2"},
       {{"run", "--noise", "uniform:0"}, "uniform takes 2 value(s), got 1"},
       {{"run", "--noise", "constant:nan"}, "'nan' is not a finite number"},
       {{"run", "--noise", "constant:2x"}, "'2x' is not a number"},
       {{"run", "--noise", "uniform:0,-1"}, "half_width = -1 is outside [0, inf)"},
       {{"run", "--noise", "gaussian:0,-0.5"}, "sigma = -0.5 is outside [0, inf)"},
       {{"run", "--x0", "1,,2"}, "--x0 (entry 2): expected a number, got nothing"},
       {{"run", "--x0", "1,2,"}, "--x0 (entry 3): expected a number, got nothing"},
       {{"run", "--window", "1"}, "--window: expected T0,T1, got 1 numbers"},
       {{"run", "--window", "1,2,3"}, "--window: expected T0,T1, got 3 numbers"},
       {{"run", "--window", "nan,2"}, "--window (entry 1): 'nan' is not a finite number"},
       {{"run", "--accumulator_limit", "-1"}, "accumulator_limit = -1 is outside [0, inf)"},
       {{"run", "--accumulator_limit", "inf"}, "accumulator_limit: 'inf' is not a finite number"},
       {{"run", "--checkpoint-every", "x", "--checkpoint", out / "c"}, "--checkpoint-every"}},
      out);
}

TEST_CASE("hard input: sizes — 0, mismatched, and more than is sane, refused with the estimate",
          "[cli][bad-input][hard-input]") {
  ScratchFolder out;
  check_refused(
      {{{"run", "--m", "0"}, "problem 'paper-linear': m = 0 is outside [1, 1e+06]"},
       {{"run", "--n", "0"}, "problem 'paper-linear': n = 0 is outside [1, 1e+06]"},
       {{"run", "--problem", "random-smooth", "--m", "1000001"},
        "m = 1000001 is outside [1, 1e+06]"},
       {{"run", "--m", "50000", "--n", "50000"},
        "m*n = 50000*50000 would need 20000 MB per dense m x n matrix"},
       {{"run", "--problem", "random-smooth", "--m", "100000", "--n", "100000"},
        "would need 80000 MB per dense m x n matrix"},
       {{"run", "--x0", "1,2"}, "x0 has 2 values, problem 'paper-linear' has 11 unknowns"},
       {{"run", "--problem", "rotation2x2", "--x0", "1,2,3"},
        "x0 has 3 values, problem 'rotation2x2' has 2"},
       {{"run", "--tf", "1e12", "--dt", "1e-3"},
        "(tf - t0) / dt = 1e+15 samples exceeds the limit of 1e9"},
       {{"run", "--tf", "1e6", "--m", "1000", "--n", "2000", "--trace-state", "--trace",
         out / "t.csv"},
        "trace (1e+08 rows of 2004 columns) would write about 4.37 TiB, more than the limit of "
        "64 GiB"},
       {{"run", "--checkpoint", out / "c", "--checkpoint-every", "0"},
        "--checkpoint-every = 0 must be at least 1"},
       {{"run", "--checkpoint", out / "c", "--checkpoint-every", "-5"},
        "--checkpoint-every: '-5' is not a count (an integer >= 0)"},
       {{"run", "--checkpoint-every", "5"}, "--checkpoint-every needs --checkpoint FILE"}},
      out);
  CHECK(only(out, {}));
}

TEST_CASE("hard input: spans and windows", "[cli][bad-input][hard-input]") {
  ScratchFolder out;
  check_refused({{{"run", "--tf", "0"}, "tf = 0 must be greater than t0 = 0"},
                 {{"run", "--t0", "5", "--tf", "1"}, "tf = 1 must be greater than t0 = 5"},
                 {{"run", "--window", "3,1"}, "window [3, 1) is empty"},
                 {{"run", "--window", "2,2"}, "window [2, 2) is empty"},
                 {{"run", "--window", "20,30"},
                  "window [20, 30) holds no sample of t in [0, 10) with dt = 0.01"},
                 {{"run", "--tf", "1", "--dt", "0.3", "--window", "0.1,0.2"},
                  "window [0.1, 0.2) holds no sample"},
                 {{"run", "--t0", "1e20", "--tf", "2e20", "--dt", "1"},
                  "dt = 1 is below the spacing of doubles at t0 = 1e+20 or tf = 2e+20: time would "
                  "not advance"}},
                out);
}

TEST_CASE("hard input: paths — missing folder, a directory, unwritable, not a regular file",
          "[cli][bad-input][hard-input]") {
  ScratchFolder out, places;
  std::filesystem::create_directory(places / "folder");
  std::ofstream(places / "file") << "x";
  REQUIRE(::symlink((places / "file").c_str(), (places / "link.csv").c_str()) == 0);
  REQUIRE(::mkfifo((places / "fifo").c_str(), 0644) == 0);
  std::ofstream(places / "not-a-checkpoint.csv") << "k,t,residual\n0,0,1\n";
  check_refused(
      {{{"run", "--trace", places / "missing/t.csv"},
        "trace file '" + places.path() + "/missing/t.csv': folder '" + places.path() +
            "/missing' does not exist"},
       {{"run", "--trace", places / "folder"}, "is a directory; refusing to replace it"},
       {{"run", "--trace", places / "folder/"}, "names a folder, not a file"},
       {{"run", "--trace", places / "file/t.csv"}, "'" + places.path() + "/file' is not a folder"},
       {{"run", "--trace", "/proc/t.csv"}, "cannot create a file in folder '/proc'"},
       {{"run", "--trace", places / "link.csv"}, "is a symbolic link; refusing to replace it"},
       {{"run", "--trace", places / "fifo"}, "is a FIFO; refusing to replace it"},
       {{"run", "--trace", "/dev/null"}, "'/dev/null' is a device; refusing to replace it"},
       {{"run", "--trace", "/dev/stdout"}, "'/dev/stdout' is a symbolic link"},
       {{"run", "--checkpoint", places / "missing/c"},
        "checkpoint file '" + places.path() + "/missing/c': folder"},
       {{"run", "--checkpoint", "/proc/c"}, "checkpoint file '/proc/c': cannot create a file"},
       {{"run", "--resume", places / "none"},
        "cannot read checkpoint '" + places.path() + "/none': No such file"},
       {{"run", "--resume", places / "folder"},
        "cannot read checkpoint '" + places.path() + "/folder': it is a directory"},
       {{"run", "--resume", places / "not-a-checkpoint.csv"}, "is cut off or not a checkpoint"},
       // The other outputs of a run are checked before it as well.
       {{"run", "--json", places / "folder"}, "--json file '" + places.path() + "/folder' is a "
                                                "directory; refusing to replace it"},
       {{"run", "--json", places / "missing/s.json"}, "does not exist"},
       {{"run", "--json", places / "link.csv"}, "is a symbolic link; refusing to replace it"},
       {{"run", "--dump", places / "fifo"}, "is a FIFO; refusing to replace it"},
       // An empty path names no file: refused, not read as "no output".
       {{"run", "--trace", ""}, "--trace: the path is empty"},
       {{"run", "--json", ""}, "--json: the path is empty"},
       {{"run", "--plot", ""}, "--plot: the path is empty"},
       {{"run", "--dump", ""}, "--dump: the path is empty"},
       {{"run", "--checkpoint", ""}, "--checkpoint: the path is empty"},
       {{"run", "--resume", ""}, "--resume: the path is empty"},
       // Two outputs onto one file, or an output onto an input, before any sample.
       {{"run", "--trace", places / "same", "--checkpoint", places / "same"},
        "trace file and checkpoint file name the same file"},
       {{"run", "--trace", places / "same.png", "--plot", places / "same.png"},
        "trace file and --plot file name the same file"}},
      out);
  CHECK(only(places, {"folder", "file", "link.csv", "fifo", "not-a-checkpoint.csv"}));
  CHECK(read_text(places / "file") == "x");
}

TEST_CASE("hard input: a resumed run takes nothing but outputs beside its checkpoint",
          "[cli][bad-input][hard-input][checkpoint]") {
  ScratchFolder out, places;
  const std::string checkpoint = places / "c.ckpt";
  REQUIRE(
      run_cli_process({"run", "--tf", "2", "--checkpoint", checkpoint, "--checkpoint-every", "50"},
                      places / "log")
          .code == 0);
  std::string damaged = read_text(checkpoint);
  damaged.replace(damaged.find("next-sample "), 12, "next-sample 1");
  std::ofstream(places / "damaged.ckpt") << damaged;
  check_refused(
      {{{"run", "--resume", checkpoint, "--dt", "0.1"}, "--dt cannot be given with --resume"},
       {{"run", "--resume", checkpoint, "--problem", "rotation2x2"},
        "--problem cannot be given with --resume"},
       {{"run", "--resume", checkpoint, "--set", "theta=0.5"},
        "--set cannot be given with --resume"},
       {{"run", "--resume", checkpoint, "--theta", "0.5"}, "--theta cannot be given with --resume"},
       {{"run", std::string(TVSOLVE_SOURCE_DIR) + "/examples/table1-mni-constant.toml",
         "--resume", checkpoint},
        "an experiment file cannot be given with --resume"},
       {{"run", "--resume", checkpoint, "--dump", places / "d.toml"},
        "--dump cannot be given with --resume"},
       {{"run", "--dump", places / "d.toml", "--checkpoint", places / "c2"},
        "--dump writes the experiment file and does not run"},
       {{"run", "--resume", places / "damaged.ckpt"},
        "is damaged: its content does not match its hash"},
       {{"run", "--resume", checkpoint, "--trace", places / "missing/t.csv"}, "does not exist"}},
      out);
}

TEST_CASE("hard input: gains at and past the stability boundaries, with the allowed range",
          "[cli][bad-input][hard-input]") {
  ScratchFolder out;
  check_refused(
      {{{"run", "--theta", "0"}, "stepper 'mni': theta = 0 is outside (0, 1)"},
       {{"run", "--theta", "1"}, "stepper 'mni': theta = 1 is outside (0, 1)"},
       {{"run", "--theta", "1.0000000000000002"}, "theta = 1.0000000000000002 is outside (0, 1)"},
       {{"run", "--theta", "-0.25"}, "theta = -0.25 is outside (0, 1)"},
       {{"run", "--stepper", "znn", "--eta", "0"}, "stepper 'znn': eta = 0 is outside (0, 2)"},
       {{"run", "--stepper", "znn", "--eta", "2"}, "stepper 'znn': eta = 2 is outside (0, 2)"},
       {{"run", "--stepper", "znn", "--eta", "2.0000000000000004"},
        "eta = 2.0000000000000004 is outside (0, 2)"},
       {{"run", "--stepper", "zdt", "--eta", "1"}, "stepper 'zdt': eta = 1 is outside (0, 1)"},
       {{"run", "--stepper", "zdt", "--eta", "0"}, "stepper 'zdt': eta = 0 is outside (0, 1)"},
       {{"run", "--stepper", "nsn", "--a1", "0"}, "stepper 'nsn': a1 = 0 is outside (0, 2)"},
       {{"run", "--stepper", "nsn", "--a1", "2"}, "stepper 'nsn': a1 = 2 is outside (0, 2)"},
       {{"run", "--stepper", "nsn", "--a2", "0"}, "stepper 'nsn': a2 = 0 is outside (0, inf)"},
       {{"run", "--stepper", "nsn", "--a1", "1", "--a2", "2"},
        "stepper 'nsn': a1 = 1, a2 = 2 is outside the stable region (Jury's test, "
        "docs/theory.md) (rule: 2*a1 + a2 < 4)"},
       {{"run", "--stepper", "nsn", "--a1", "1.9", "--a2", "0.2"},
        "a1 = 1.9, a2 = 0.2 is outside the stable region"}},
      out);
  // Just inside each boundary the run is made.
  ScratchFolder logs;
  for (const std::vector<std::string>& gains : std::vector<std::vector<std::string>>{
           {"--stepper", "mni", "--theta", "0.999"},
           {"--stepper", "mni", "--theta", "1e-9"},
           {"--stepper", "znn", "--eta", "1.999"},
           {"--stepper", "zdt", "--eta", "0.999"},
           {"--stepper", "nsn", "--a1", "1", "--a2", "1.99"},
           {"--stepper", "nsn", "--a1", "1.95", "--a2", "0.09"}}) {
    std::vector<std::string> args = {"run", "--problem", "rotation2x2", "--tf", "2"};
    args.insert(args.end(), gains.begin(), gains.end());
    INFO(gains[1] << " " << gains[3]);
    const auto f = run_cli_process(args, logs / "out.txt");
    CHECK(f.code == 0);
    CHECK_THAT(f.text, Catch::Contains("tvsolve: completed"));
  }
}

TEST_CASE("hard output: a closed or full standard output is an error", "[cli][hard-input]") {
  // /dev/full as stdout: every write fails with ENOSPC.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int fd = ::open("/dev/full", O_WRONLY);
    const int null = ::open("/dev/null", O_WRONLY);
    if (fd < 0 || null < 0) ::_exit(120);
    ::dup2(fd, 1);
    ::dup2(null, 2);
    ::execl(TVSOLVE_CLI_PATH, TVSOLVE_CLI_PATH, "list", static_cast<char*>(nullptr));
    ::_exit(121);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
}

TEST_CASE("hard output: a full disk during the trace is reported, exit 1, no file left",
          "[cli][hard-input]") {
  ScratchFolder out, logs;
  const auto f =
      run_cli_process({"run", "--tf", "100", "--trace", out / "t.csv"}, logs / "log", 8192);
  CHECK(f.code == 1);
  CHECK_THAT(f.text, Catch::Contains("tvsolve: error: cannot write trace file '" + out.path() +
                                     "/t.csv': File too large"));
  CHECK(only(out, {}));
}

namespace {

using namespace tvsolve;

// f = (x − 1) up to t_bad, then a fault chosen by the test.
enum class Fault { NaNResidual, NaNJacobian, Unevaluable, ZeroJacobian };

class FaultyProblem final : public Problem {
 public:
  FaultyProblem(Fault fault, double t_bad) : fault_(fault), t_bad_(t_bad) {}
  std::string name() const override { return "faulty"; }
  int rows() const override { return 2; }
  int cols() const override { return 3; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    Eigen::MatrixXd J(2, 3);
    J << 1, 0, 0.5, 0, 1, -0.5;
    out.f = J * x - Eigen::Vector2d(std::sin(t), 1.0);
    if (request.jacobian) out.J_f_x = J;
    if (request.time_derivative) out.f_t = Eigen::Vector2d(-std::cos(t), 0.0);
    if (t < t_bad_) return;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (fault_) {
      case Fault::NaNResidual: out.f[1] = nan; break;
      case Fault::NaNJacobian:
        if (request.jacobian) out.J_f_x(0, 2) = nan;
        break;
      case Fault::Unevaluable: out.fail("no configuration reaches the target at t = 0.5"); break;
      case Fault::ZeroJacobian:
        if (request.jacobian) out.J_f_x.setZero();
        break;
    }
  }

 private:
  Fault fault_;
  double t_bad_;
};

}  // namespace

TEST_CASE("numerical trouble ends in its documented status with the samples kept",
          "[simulate][hard-input]") {
  const Plugins& plugins = builtin_plugins();
  SimulateOptions o;
  o.tf = 1.0;
  o.dt = 0.01;
  for (const std::string& backend : plugins.backends.names()) {
    // The faulty problem is dense: a backend for sparse J only (petsc) refuses it at reset.
    if (!plugins.backends.create(backend, {})->accepts(JacobianStorage::Dense, 2, 3, nullptr))
      continue;
    INFO("backend " << backend);
    for (const auto& [fault, allowed] :
         std::initializer_list<std::pair<Fault, std::vector<RunStatus>>>{
             {Fault::NaNResidual, {RunStatus::NonFinite}},
             {Fault::NaNJacobian, {RunStatus::NonFinite, RunStatus::Singular}},
             {Fault::Unevaluable, {RunStatus::EvaluationFailed}},
             // Rank loss: a minimum-norm backend makes a zero correction and goes on; the
             // others stop as singular. Either way, nothing non-finite.
             {Fault::ZeroJacobian, {RunStatus::Completed, RunStatus::Singular}}}) {
      INFO("fault " << static_cast<int>(fault));
      const FaultyProblem problem(fault, 0.5);
      auto stepper = plugins.stepper("mni", {}, backend);
      const Result r =
          simulate(problem, *stepper, *make_zero_disturbance(), Eigen::VectorXd::Zero(3), o);
      CHECK(std::find(allowed.begin(), allowed.end(), r.summary.status) != allowed.end());
      CHECK(r.x_final.allFinite());
      if (r.summary.status != RunStatus::Completed) {
        CHECK(r.summary.samples >= 50);  // the samples before t = 0.5 are kept
        CHECK(r.trace.size() == static_cast<std::size_t>(r.summary.samples));
        CHECK_THAT(r.summary.message, Catch::Contains("kept the"));
      }
      for (std::size_t i = 0; i + 1 < r.trace.size(); ++i)
        CHECK(std::isfinite(r.trace[i].residual));
    }
  }
}

TEST_CASE("gains past the boundary, unchecked, diverge into a status, not a crash",
          "[simulate][hard-input]") {
  auto cod = [] { return builtin_plugins().backends.create("cod", {}); };
  const auto problem = builtin_plugins().problem("rotation2x2");
  SimulateOptions o;
  o.tf = 20.0;
  o.dt = 0.01;
  Nsn outside(cod(), NsnOptions{1.0, 2.05}, GainCheck::Unchecked);  // a root at z = −1.05
  const Result r =
      simulate(*problem, outside, *make_zero_disturbance(), problem->default_initial_state(), o);
  CHECK(r.summary.status == RunStatus::Diverged);
  CHECK(r.summary.samples < 2000);
  CHECK_THROWS_WITH(
      Nsn(cod(), NsnOptions{1.0, std::numeric_limits<double>::infinity()}, GainCheck::Unchecked),
      Catch::Contains("gains must be finite"));
}

TEST_CASE("more samples in memory than is sane is refused with the estimate",
          "[simulate][hard-input]") {
  SimulateOptions o;
  o.tf = 1e7;
  o.dt = 0.01;  // 1e9 samples, 32 bytes each, kept in memory
  std::string why;
  CHECK_FALSE(o.IsValid(&why));
  CHECK_THAT(why,
             Catch::Contains("keep_trace of 1e+09 samples would hold about 29.8 GiB in memory") &&
                 Catch::Contains("set keep_trace = false"));
  o.keep_trace = false;
  CHECK(o.IsValid(&why));
}

TEST_CASE("the work budget of a request refuses what is not sane, with its parts",
          "[work-budget][hard-input]") {
  WorkEstimate study;
  study.runs = 5.0 * 1e7;  // --count 5 --seeds 10000000
  study.samples_per_run = 1000;
  CHECK_THROWS_WITH(check_work_budget("study noise", study),
                    "study noise asks for 5e+10 samples (5e+07 runs of 1000), more than the limit "
                    "of 1e+10; ask for fewer runs or samples");
  WorkLimits generous;
  generous.samples = 1e11;
  CHECK_NOTHROW(check_work_budget("study noise", study, generous));
  WorkEstimate memory;
  memory.memory_bytes = 20.0 * (1ull << 30);
  CHECK_THROWS_WITH(
      check_work_budget("batch", memory),
      Catch::Contains("batch would hold about 20 GiB in memory, more than the limit of 16 GiB"));
  WorkEstimate nan;
  nan.samples_per_run = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(check_work_budget("x", nan), Catch::Contains("not a finite count"));
  CHECK(format_bytes(800) == "800 B");
  CHECK(format_bytes(1536) == "1.5 KiB");
}

TEST_CASE("hard input: a study's file stem and its total work, refused before any run",
          "[cli][bad-input][hard-input][study]") {
  ScratchFolder out;
  const std::string reports = out / "reports";
  // `--name` is a file stem inside --out, never a path out of it.
  check_refused({{{"study", "order", "--no-plots", "--out", reports, "--name", "../x"},
                  "--name '../x' contains '/'"},
                 {{"study", "noise", "--no-plots", "--out", reports, "--name", ".."},
                  "--name '..' starts with '.'"},
                 // --count 60 halves dt 59 times: 1.4e21 samples over the five steppers.
                 {{"study", "order", "--no-plots", "--out", reports, "--count", "60"},
                  "order study asks for"},
                 {{"study", "noise", "--no-plots", "--out", reports, "--count", "100", "--seeds",
                   "100000000"},
                  "noise study asks for 5e+13 samples (5e+10 runs of 1000), more than the limit "
                  "of 1e+10"}},
                out);
  CHECK(only(out, {}));  // no report folder was made, nothing was written beside it
  CHECK_FALSE(std::filesystem::exists(out.path() + "/../x.md"));
}
