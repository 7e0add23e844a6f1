// Checkpoints: the text format round-trips exactly and refuses damage; a run
// resumed from one computes the uninterrupted run's samples bit for bit.
#include "tvsolve/builtin.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/problems/velocity_tracking.hpp"
#include "tvsolve/problems/tracking.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace {

using namespace tvsolve;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

Checkpoint example() {
  Checkpoint c;
  c.spec.problem = "random-smooth";
  c.spec.problem_settings.set("m", "3").set("n", "5");
  c.spec.stepper = "nsn";
  c.spec.gains.set("a1", "0.7").set("weird key", "a value with spaces, 100% and \xc3\xa9\n");
  c.spec.backend = "dls";
  c.spec.backend_settings.set("damping", "1e-3").set("empty", "");
  c.spec.noise = {"uniform:0,2", "constant:1e-300"};
  c.spec.seed = 18446744073709551615ull;
  c.spec.options.t0 = -0.0;
  c.spec.options.tf = 10.000000000000002;
  c.spec.options.dt = 0.1;
  c.spec.options.injection = NoiseInjection::Raw;
  c.spec.options.window_set = true;
  c.spec.options.window = {1.0 / 3.0, 7.5};
  c.spec.options.divergence_threshold = 1e300;
  c.spec.options.divergence_growth = 12345.5;
  c.spec.x0 = {1.0, -2.5, 4.9406564584124654e-324, 0.1, 1e-310};
  c.every = 250;
  RunState& p = c.progress;
  p.next_sample = 37;
  p.samples = 37;
  p.window_samples = 4;
  p.window_max = 0.30000000000000004;
  p.residual_scale = 2.2360679774997898;
  p.solver_iterations = 12;
  p.max_solver_iterations = 5;
  p.update_seconds = 1.25e-3;
  p.wall_seconds = 2.0;
  p.stepper.stepper = "nsn";
  p.stepper.steps = 37;
  p.stepper.x = Eigen::VectorXd::LinSpaced(5, -1.0, 1.0) / 3.0;
  p.stepper.x[2] = std::numeric_limits<double>::infinity();
  p.stepper.parts["accumulator"] = Eigen::VectorXd::Constant(3, std::nextafter(1.0, 2.0));
  p.problem_state["warm start"] = Eigen::VectorXd::Constant(2, -1e-320);
  return c;
}

}  // namespace

TEST_CASE("a checkpoint round-trips every value exactly", "[checkpoint]") {
  const Checkpoint c = example();
  const std::string text = format_checkpoint(c);
  CHECK(text.rfind("tvsolve-checkpoint 3\n", 0) == 0);
  const Checkpoint back = parse_checkpoint(text);
  CHECK(format_checkpoint(back) == text);
  CHECK(back.spec.problem == c.spec.problem);
  CHECK(back.spec.problem_settings.entries() == c.spec.problem_settings.entries());
  CHECK(back.spec.gains.entries() == c.spec.gains.entries());
  CHECK(back.spec.backend_settings.entries() == c.spec.backend_settings.entries());
  CHECK(back.spec.noise == c.spec.noise);
  CHECK(back.spec.seed == c.spec.seed);
  CHECK(same_bits(back.spec.options.t0, -0.0));
  CHECK(same_bits(back.spec.options.tf, c.spec.options.tf));
  CHECK(same_bits(back.spec.options.dt, c.spec.options.dt));
  CHECK(back.spec.options.injection == NoiseInjection::Raw);
  CHECK(back.spec.options.window_set);
  CHECK(same_bits(back.spec.options.window.t_begin, c.spec.options.window.t_begin));
  CHECK(same_bits(back.spec.options.divergence_threshold, 1e300));
  CHECK(same_bits(back.spec.options.divergence_growth, 12345.5));
  REQUIRE(back.spec.x0.size() == c.spec.x0.size());
  for (std::size_t i = 0; i < c.spec.x0.size(); ++i)
    CHECK(same_bits(back.spec.x0[i], c.spec.x0[i]));
  CHECK(back.every == 250);
  // Every field by name: one added to RunState stops this compiling until it is checked.
  const auto& [next_sample, stepper, problem_state, samples, window_samples, window_max,
               solver_iterations, max_solver_iterations, update_seconds, wall_seconds,
               residual_scale] = back.progress;
  CHECK(next_sample == 37);
  CHECK(samples == 37);
  CHECK(window_samples == 4);
  CHECK(same_bits(window_max, 0.30000000000000004));
  CHECK(solver_iterations == 12);
  CHECK(max_solver_iterations == 5);
  CHECK(same_bits(update_seconds, 1.25e-3));
  CHECK(same_bits(wall_seconds, 2.0));
  CHECK(same_bits(residual_scale, 2.2360679774997898));
  CHECK(stepper.stepper == "nsn");
  CHECK(stepper.steps == 37);
  CHECK(same_bits(stepper.x, c.progress.stepper.x));
  CHECK(stepper.parts.size() == 1);
  CHECK(same_bits(stepper.parts.at("accumulator"), c.progress.stepper.parts.at("accumulator")));
  CHECK(problem_state.size() == 1);
  CHECK(same_bits(problem_state.at("warm start"), c.progress.problem_state.at("warm start")));
}

// How the ranks of an MPI run compare what they run (run_command.cpp, tests/mpi/cli_traces.py).
TEST_CASE("a description's canonical text and hash tell equal specs from different ones",
          "[checkpoint][distributed]") {
  const RunSpec spec = example().spec;
  RunSpec same = spec;
  same.options.interrupt = nullptr;  // the hooks are no part of the description
  CHECK(description_text(same) == description_text(spec));
  CHECK(description_hash(same) == description_hash(spec));
  CHECK(description_difference(same, spec).empty());
  // It reads back as the spec it was written from.
  CHECK(description_text(parse_description(description_text(spec))) == description_text(spec));

  // Each change is seen, and named with both values, this side's first.
  const auto differs = [&spec](const RunSpec& other, const std::string& named) {
    INFO(named);
    CHECK(description_text(other) != description_text(spec));
    CHECK(description_hash(other) != description_hash(spec));
    CHECK(description_difference(other, spec) == named);
  };
  RunSpec stepper = spec;
  stepper.stepper = "znn";
  differs(stepper, "stepper 'znn' vs 'nsn'");
  RunSpec size = spec;
  size.problem_settings.set("n", "6");
  differs(size, "problem setting n '6' vs '5'");
  RunSpec unset = spec;
  unset.problem_settings = Config().set("m", "3");
  differs(unset, "problem setting n unset vs '5'");
  RunSpec tf = spec;
  tf.options.tf = 10.0;  // one ulp-scale step from the example's 10.000000000000002
  differs(tf, "tf '10' vs '10.000000000000002'");
  RunSpec seed = spec;
  seed.seed = 2;
  differs(seed, "seed '2' vs '18446744073709551615'");
  RunSpec x0 = spec, other_x0 = spec;
  x0.x0 = {1.0, 0.5};
  other_x0.x0 = {1.0, 0.25};
  CHECK(description_difference(x0, other_x0) == "x0 '1,0.5' vs '1,0.25'");
  // A long x0 is named by its size and hash, still on one line and still told apart.
  x0.x0.assign(10, 1.0);
  other_x0.x0 = x0.x0;
  other_x0.x0[9] = 2.0;
  const std::string named = description_difference(x0, other_x0);
  CHECK(named.rfind("x0 '10 values, hash ", 0) == 0);
  CHECK(named.find(" vs '10 values, hash ") != std::string::npos);
  CHECK(named.find('\n') == std::string::npos);
}

TEST_CASE("a damaged, cut-off or foreign checkpoint is refused with its line",
          "[checkpoint][bad-input]") {
  const std::string good = format_checkpoint(example());
  // Re-signs an edited body, so that the parser, not the hash, must find the fault.
  auto signed_text = [](const std::string& body) { return body + checkpoint_end_line(body); };
  const std::string body = good.substr(0, good.rfind("end "));
  CHECK(signed_text(body) == good);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string b = body;
    const auto at = b.find(from);
    REQUIRE(at != std::string::npos);
    return signed_text(b.replace(at, from.size(), to));
  };
  for (const auto& [text, message] : std::initializer_list<std::pair<std::string, const char*>>{
           {"", "is empty or cut off"},
           {good.substr(0, good.size() / 2), "cut off"},
           {good.substr(0, good.size() - 1), "cut off"},
           {std::string(good).replace(good.find("next-sample 37"), 14, "next-sample 38"),
            "does not match its hash"},
           {replaced("tvsolve-checkpoint 3", "tvsolve-checkpoint 2"),
            "version 2 is not the version 3"},
           {replaced("tvsolve-checkpoint 3", "tvsolve-checkpoint 4"),
            "version 4 is not the version 3"},
           {replaced("tvsolve-checkpoint 3", "something-else 3"), "not a tvsolve checkpoint"},
           {replaced("residual-scale ", "residual-scale 1 "), "expected 1 value(s), got 2"},
           {replaced("next-sample 37\n", "next-sample 37\nnext-sample 38\n"),
            "(next-sample): given twice"},
           {replaced("next-sample 37\n", "next-sample 3x\n"), "'3x' is not a count"},
           {replaced("next-sample 37\n", "next-sample -1\n"), "'-1' is not a count"},
           {replaced("next-sample 37\n", ""), "lacks its 'next-sample' record"},
           {replaced("max-solver-iterations 5\n", ""), "lacks its 'max-solver-iterations' record"},
           {replaced("max-solver-iterations 5\n", "max-solver-iterations 2147483648\n"),
            "the count 2147483648 is too large"},
           {replaced("state-x 5 ", "state-x 6 "), "declares 6 values, holds 5"},
           {replaced("state-x 5 ", "state-x 99999999999999999999 "), "is more than 9223372036854775807"},
           {replaced("window-max ", "window-max 1 "), "expected 1 value(s), got 2"},
           {replaced("injection raw", "injection sideways"),
            "noise injection 'sideways' is unknown"},
           {replaced("seed 18446744073709551615", "seed -1"), "'-1' is not a count"},
           {replaced("stepper nsn", "stepper ns%4"), "a cut-off %-escape"},
           {replaced("stepper nsn", "stepper ns%zz"), "a malformed %-escape"},
           {replaced("every 250\n", "every 250\nbogus 1\n"), "(bogus): unknown record"},
           {replaced("every 250\n", "every 250\n\n"), "unknown record"},
           {replaced("gains a1 0.7\n", "gains a1 0.7\ngains a1 0.8\n"),
            "setting 'a1' given twice"},
           {replaced("window 2 ", "window 3 "), "declares 3 values, holds 2"},
           {replaced("window 2 0x", "window 1 0x"), "declares 1 values, holds 2"}}) {
    INFO(text.substr(0, 200));
    CHECK_THROWS_WITH(parse_checkpoint(text, "checkpoint 'c.txt'"),
                      Catch::Contains("checkpoint 'c.txt'") && Catch::Contains(message));
  }
}

namespace {

// One run split at sample k0: the first part saves its progress there, the
// second resumes from the progress after a trip through the text format.
struct Split {
  Result whole, resumed;
  long k0 = 0;
};

Split run_split(const RunSpec& spec, long k0) {
  const Plugins& plugins = builtin_plugins();
  Split out;
  out.k0 = k0;
  {
    RunParts parts = make_run(plugins, spec);
    out.whole =
        simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, spec.options);
  }
  std::string text;
  {
    RunParts parts = make_run(plugins, spec);
    SimulateOptions o = spec.options;
    o.checkpoint_every = k0;
    o.checkpoint = [&](const RunState& p) {
      if (p.next_sample == k0) text = format_checkpoint(Checkpoint{spec, k0, p});
    };
    simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, o);
  }
  REQUIRE_FALSE(text.empty());
  const Checkpoint saved = parse_checkpoint(text);
  RunParts parts = make_run(plugins, saved.spec);
  out.resumed = resume(*parts.problem, *parts.stepper, *parts.disturbance, saved.spec.options,
                       saved.progress);
  return out;
}

// resume()'s promise (simulate.hpp): the resumed summary is the whole run's, bit
// for bit, timings apart; its message says where it resumed. The structured
// binding names every field, so a field added to Summary (or Window) stops this
// compiling until it is compared here.
void check_same_summary(const Summary& whole, const Summary& resumed, long k0) {
  const auto& [status, message, problem, stepper, backend, disturbance, dt, samples, steps,
               window, window_samples, mssre, actpu, wall_seconds, solver_iterations,
               max_solver_iterations] = resumed;
  const auto& [t_begin, t_end] = window;
  (void)actpu;  // timings: two runs never take the same time
  (void)wall_seconds;
  CHECK(status == whole.status);
  CHECK(message == whole.message + " (resumed at k = " + std::to_string(k0) + ")");
  CHECK(problem == whole.problem);
  CHECK(stepper == whole.stepper);
  CHECK(backend == whole.backend);
  CHECK(disturbance == whole.disturbance);
  CHECK(same_bits(dt, whole.dt));
  CHECK(samples == whole.samples);
  CHECK(steps == whole.steps);
  CHECK(same_bits(t_begin, whole.window.t_begin));
  CHECK(same_bits(t_end, whole.window.t_end));
  CHECK(window_samples == whole.window_samples);
  CHECK(same_bits(mssre, whole.mssre));
  CHECK(solver_iterations == whole.solver_iterations);
  CHECK(max_solver_iterations == whole.max_solver_iterations);
}

// Every field of a sample, bound by name for the same reason.
bool same_sample(const Sample& whole, const Sample& resumed) {
  const auto& [k, t, residual, iterations] = resumed;
  return k == whole.k && same_bits(t, whole.t) && same_bits(residual, whole.residual) &&
         iterations == whole.iterations;
}

void check_same_run(const Split& s) {
  check_same_summary(s.whole.summary, s.resumed.summary, s.k0);
  CHECK(same_bits(s.whole.x_final, s.resumed.x_final));
  REQUIRE(s.resumed.trace.size() + static_cast<std::size_t>(s.k0) == s.whole.trace.size());
  for (std::size_t i = 0; i < s.resumed.trace.size(); ++i) {
    const Sample &w = s.whole.trace[i + static_cast<std::size_t>(s.k0)], &r = s.resumed.trace[i];
    if (!same_sample(w, r)) {
      FAIL_CHECK("sample " << w.k << " differs: k " << r.k << ", residual " << w.residual
                           << " against " << r.residual << ", iterations " << w.iterations
                           << " against " << r.iterations);
      break;
    }
  }
}

// Whether the spec's backend serves its problem: false when reset refuses it (a dense
// 3 x 5 problem for a sparse-only backend, a sparse one for a dense-only backend, or a
// backend not compiled in).
bool serves(const RunSpec& spec) {
  RunParts probe = make_run(builtin_plugins(), spec);
  try {
    probe.stepper->reset(*probe.problem, probe.x0);
  } catch (const std::invalid_argument&) {
    return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a resumed run equals the uninterrupted one bit for bit: every rule and backend",
          "[checkpoint]") {
  const Plugins& plugins = builtin_plugins();
  for (const std::string& stepper : plugins.steppers.names())
    for (const std::string& backend : plugins.backends.names()) {
      RunSpec spec;
      spec.problem = "random-smooth";
      spec.problem_settings.set("m", "3").set("n", "5").set("seed", "4");
      spec.stepper = stepper;
      spec.backend = backend;
      spec.noise = {"uniform:1,2", "harmonic:3,0.5"};
      spec.seed = 9;
      spec.options.tf = 3.0;
      spec.options.dt = 0.01;
      if (!serves(spec)) continue;
      INFO(stepper << " with " << backend);
      check_same_run(run_split(spec, 137));
    }
}

// The backends that serve a sparse J, with the state they carry from solve to solve:
// cg's warm start, petsc's history of solves. What cannot be saved, a kept
// preconditioner (cg's lagged CHOLMOD factor, petsc's AMG hierarchy), is built
// afresh by the resumed run; rebuilt at every sample, nothing differs.
TEST_CASE("a resumed sparse run equals the uninterrupted one bit for bit: every sparse backend",
          "[checkpoint][sparse]") {
  const Plugins& plugins = builtin_plugins();
  int ran = 0;
  for (const std::string& backend : plugins.backends.names()) {
    RunSpec spec;
    spec.problem = "grid-linear";
    spec.problem_settings.set("n", "400").set("kind", "laplacian");
    spec.stepper = "mni";
    spec.backend = backend;
    if (backend == "cg") spec.backend_settings.set("preconditioner", "jacobi");
    if (backend == "petsc") spec.backend_settings.set("preconditioner", "hypre").set("refresh", "0");
    // Smooth noise: cg's warm start then makes its cold first solves the costliest.
    spec.noise = {"constant:1", "harmonic:3,0.5"};
    spec.seed = 3;
    spec.options.tf = 0.6;
    spec.options.dt = 0.01;
    if (!serves(spec)) continue;
    INFO(backend);
    const Split split = run_split(spec, 23);
    check_same_run(split);
    // cg's most iterations in one update come before k0: only the checkpoint can
    // carry them into the resumed summary.
    if (backend == "cg") {
      int after = 0;
      for (const Sample& r : split.resumed.trace) after = std::max(after, r.iterations);
      CHECK(split.whole.summary.max_solver_iterations > after);
    }
    ++ran;
  }
  CHECK(ran >= 2);  // cg at least, and the direct sparse backends where SuiteSparse is in
}

TEST_CASE("a resumed run equals the uninterrupted one on the robots", "[checkpoint][robots]") {
  // stewart-cylinder carries a warm start in its workspace (Problem::save_workspace).
  for (const std::string problem : {"stewart-cylinder", "puma560-tricuspid", "serial-butterfly"}) {
    INFO(problem);
    RunSpec spec;
    spec.problem = problem;
    spec.stepper = "zdt";
    spec.noise = {"gaussian:0,0.5"};
    spec.options.tf = 1.0;
    spec.options.dt = 0.005;
    check_same_run(run_split(spec, 77));
  }
}

// A checkpoint inside the MSSRE window, after the window's largest residual: only the saved
// window maximum can carry that residual into the resumed summary (the resumed samples are all
// smaller). The other resume tests checkpoint before the window (the default window is the
// second half) or before its maximum, where a resumed run that forgot the maximum would still
// report the right MSSRE.
TEST_CASE("a run resumed inside the window after its maximum keeps the maximum",
          "[checkpoint]") {
  for (const std::string& stepper : builtin_plugins().steppers.names()) {
    RunSpec spec;
    spec.problem = "random-smooth";
    spec.problem_settings.set("m", "3").set("n", "5").set("seed", "4");
    spec.stepper = stepper;
    // The window is the whole run, so its maximum is the initial error of x0, which every
    // rule then shrinks below what the noise keeps up.
    spec.x0 = {2.0, -2.0, 2.0, -2.0, 2.0};
    spec.noise = {"uniform:0,1"};
    spec.options.tf = 3.0;
    spec.options.dt = 0.01;
    spec.options.window_set = true;
    spec.options.window = {0.0, 3.0};
    if (!serves(spec)) continue;
    INFO(stepper);
    const long k0 = 137;
    const Split split = run_split(spec, k0);
    // The premise: the whole run's maximum lies in the window before k0, above every
    // sample the resumed run computes.
    double before = -1, after = -1;
    for (const Sample& s : split.whole.trace) {
      (s.k < k0 ? before : after) = std::max(s.k < k0 ? before : after, s.residual);
    }
    REQUIRE(before > after);
    REQUIRE(split.whole.summary.mssre == before);
    check_same_run(split);
  }
}

TEST_CASE("an interrupted run saves where it stopped and resumes from there", "[checkpoint]") {
  RunSpec spec;
  spec.noise = {"constant:200"};
  spec.options.tf = 4.0;
  const Plugins& plugins = builtin_plugins();
  std::atomic<bool> interrupt{false};
  struct RaiseAt final : Observer {
    std::atomic<bool>* flag;
    long at;
    void on_sample(const Sample& s, const Eigen::VectorXd&) override {
      if (s.k == at) flag->store(true);
    }
  } raise_at;
  raise_at.flag = &interrupt;
  raise_at.at = 250;
  std::vector<RunState> saved;
  RunParts parts = make_run(plugins, spec);
  SimulateOptions o = spec.options;
  o.interrupt = &interrupt;
  o.checkpoint = [&](const RunState& p) { saved.push_back(p); };
  o.checkpoint_every = 100;
  const Result cut =
      simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, o, {&raise_at});
  CHECK(cut.summary.status == RunStatus::Interrupted);
  CHECK(cut.summary.samples == 251);
  REQUIRE(saved.size() == 3);  // before samples 100, 200, and 251 (the stop)
  CHECK(saved[0].next_sample == 100);
  CHECK(saved[1].next_sample == 200);
  CHECK(saved[2].next_sample == 251);
  RunParts again = make_run(plugins, spec);
  const Result rest =
      resume(*again.problem, *again.stepper, *again.disturbance, spec.options, saved[2]);
  RunParts whole = make_run(plugins, spec);
  const Result full =
      simulate(*whole.problem, *whole.stepper, *whole.disturbance, whole.x0, spec.options);
  CHECK(rest.summary.status == RunStatus::Completed);
  check_same_run(Split{full, rest, 251});
}

TEST_CASE("progress that does not fit the run is refused", "[checkpoint][bad-input]") {
  const Plugins& plugins = builtin_plugins();
  RunSpec spec;
  spec.options.tf = 1.0;
  RunParts parts = make_run(plugins, spec);
  RunState p;
  p.stepper = parts.stepper->save();
  p.stepper.x = Eigen::VectorXd::Zero(11);
  p.stepper.parts["accumulator"] = Eigen::VectorXd::Zero(10);
  auto refused = [&](const RunState& bad, const char* message) {
    INFO(message);
    CHECK_THROWS_WITH(resume(*parts.problem, *parts.stepper, *parts.disturbance, spec.options, bad),
                      Catch::Contains(message));
  };
  RunState q = p;
  q.next_sample = 100;
  q.samples = 100;
  refused(q, "continues at sample 100, outside the run's 100 samples");
  q = p;
  q.next_sample = 5;
  refused(q, "inconsistent sample counts");
  q = p;
  q.stepper.x = Eigen::VectorXd::Zero(3);
  refused(q, "has 3 unknowns, problem 'paper-linear' has 11");
  q = p;
  q.stepper.stepper = "znn";
  refused(q, "cannot restore a 'znn' state into a 'mni' stepper");
  q = p;
  q.stepper.parts.clear();
  refused(q, "needs 'accumulator' of size 10");
  q = p;
  q.problem_state["warm"] = Eigen::VectorXd::Zero(1);
  refused(q, "keeps no state between samples");
  q = p;
  q.window_max = std::nan("");
  refused(q, "non-finite summary value");
  q = p;
  q.residual_scale = std::numeric_limits<double>::infinity();
  refused(q, "non-finite summary value");
  q = p;
  q.solver_iterations = 3;
  refused(q, "inconsistent solver iteration counts");  // iterations, but none the most
  q.max_solver_iterations = 4;
  refused(q, "inconsistent solver iteration counts");  // more in one update than in all
}

TEST_CASE("a formulation with state outside the stepper cannot be checkpointed", "[checkpoint]") {
  const Plugins& plugins = builtin_plugins();
  auto problem = plugins.problem("puma560-tricuspid");
  const auto& tracking = dynamic_cast<const PositionTrackingProblem&>(*problem);
  VelocityLevel formulation(tracking);
  auto stepper = plugins.stepper("nri");
  SimulateOptions o;
  o.tf = 0.1;
  o.checkpoint = [](const RunState&) {};
  CHECK_THROWS_WITH(simulate(formulation, *stepper, *make_zero_disturbance(),
                             problem->default_initial_state(), o),
                    Catch::Contains("cannot be checkpointed"));
}
