// One problem serves many runs at once (docs/architecture.md: a problem is
// immutable, everything mutable lives in each run's Evaluation, stepper and
// disturbance). Runs on threads that share one problem and the built-in
// plugin set equal the same runs one after the other, bit for bit. Tagged
// [parallel]: scripts/sanitize.sh thread runs these under ThreadSanitizer.
#include "tvsolve/builtin.hpp"
#include "tvsolve/run_spec.hpp"

#include <catch2/catch.hpp>

#include <thread>
#include <vector>

namespace {

using namespace tvsolve;

RunSpec spec_of(const std::string& problem, const std::string& stepper, double tf) {
  RunSpec spec;
  spec.problem = problem;
  spec.stepper = stepper;
  spec.noise = {"uniform:1,0.5"};
  spec.seed = 7;
  spec.options.tf = tf;
  spec.options.keep_trace = true;
  return spec;
}

// A run of `spec` on `problem`, with its own stepper and disturbance.
Result run_on(const Problem& problem, const RunSpec& spec) {
  RunParts own = make_run(builtin_plugins(), spec);
  return simulate(problem, *own.stepper, *own.disturbance, own.x0, spec.options);
}

void check_same(const Result& a, const Result& b) {
  REQUIRE(a.trace.size() == b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k)
    REQUIRE(a.trace[k].residual == b.trace[k].residual);
  CHECK(a.summary.status == b.summary.status);
  CHECK(a.summary.mssre == b.summary.mssre);
  CHECK(a.x_final == b.x_final);
}

}  // namespace

TEST_CASE("parallel: runs on threads sharing one problem equal the serial runs",
          "[parallel][reproducibility]") {
  // The plain linear system, a robot arm (a workspace per run) and the Stewart platform
  // (an inner forward-kinematics solve, warm-started from the run's own workspace).
  const std::vector<RunSpec> specs = {spec_of("paper-linear", "mni", 2.0),
                                      spec_of("puma560-tricuspid", "nsn", 0.5),
                                      spec_of("stewart-cylinder", "znn", 0.3)};
  for (const RunSpec& spec : specs) {
    INFO(spec.problem);
    const RunParts shared = make_run(builtin_plugins(), spec);
    const Result serial = run_on(*shared.problem, spec);
    std::vector<Result> results(3);
    std::vector<std::thread> threads;
    for (Result& r : results)
      threads.emplace_back([&r, &shared, &spec] { r = run_on(*shared.problem, spec); });
    for (std::thread& t : threads) t.join();
    for (const Result& r : results) check_same(serial, r);
  }
}

TEST_CASE("parallel: the built-in plugin set is made once, from any thread", "[parallel]") {
  std::vector<const Plugins*> seen(4);
  std::vector<std::thread> threads;
  for (const Plugins*& p : seen) threads.emplace_back([&p] { p = &builtin_plugins(); });
  for (std::thread& t : threads) t.join();
  for (const Plugins* p : seen) CHECK(p == seen.front());
}
