// After the first sample, a dense step and a simulate() sample make no heap
// allocation: for every built-in dense problem (at position and, for the
// arms, velocity level), every dense backend and every rule, over whole runs
// (so that a backend's first fallback in the middle of a run is covered too); and
// every registered problem's own evaluation, dense or sparse, after the first.
// Counted by replacing malloc and operator new in this executable only
// (test_allocations_counter.cpp).
#include "test_allocations_counter.hpp"

#include "tvsolve/backends/dense.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/problems/velocity_tracking.hpp"
#include "tvsolve/steppers/common_form.hpp"

#ifdef TVSOLVE_HAVE_URDF
#include "realtime_tick.hpp"  // examples/
#endif

#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

using namespace tvsolve;

namespace {

struct Case {
  std::string problem;
  Config settings;
  bool velocity_level = false;
  double tf = 0.0;  // 0: the problem's own span (its T, or 10 s)
  double dt = 0.01;
};

std::string describe(const Case& c) {
  std::string text = c.problem;
  for (const auto& [key, value] : c.settings.entries()) text += " " + key + "=" + value;
  return text + (c.velocity_level ? " (velocity level)" : "");
}

std::vector<Case> dense_cases() {
  std::vector<Case> cases = {
      {"paper-linear", {}, false},
      {"paper-linear", Config().set("m", 7.0).set("n", 3.0), false},
      {"paper-linear", Config().set("m", 6.0).set("n", 6.0), false},
      {"paper-linear", Config().set("m", 200.0).set("n", 201.0), false, 0.05},
      {"random-smooth", {}, false},
      {"rotation2x2", {}, false},
      {"qp", {}, false},
      {"matrix-inverse", {}, false},
      {"matrix-inverse", Config().set("family", "random").set("n", 4.0), false, 1.0},
      {"pseudo-inverse", {}, false, 1.0},
      {"pseudo-inverse", Config().set("m", 4.0).set("n", 2.0), false, 1.0},
      {"sylvester", {}, false, 1.0},
      {"lyapunov", {}, false, 1.0},
      {"matrix-sqrt", Config().set("n", 3.0), false, 1.0},
#ifdef TVSOLVE_HAVE_URDF
      // The joint-limit policies' own solves (docs/robots.md, "Joint limits"), on a chain
      // with no redundancy (the noise below asks for more than the UR5's velocity limits
      // give: the clamp works at every sample, and limit_tolerance lets the runs go on) and on
      // a redundant one, whose weighting and null-space task solve at every sample.
      {"urdf-tracking", Config()
                            .set("urdf", std::string(TVSOLVE_SOURCE_DIR) + "/models/ur5.urdf")
                            .set("task", "pose")
                            .set("limits", "clamp")
                            .set("limit_tolerance", 0.5), false, 1.0},
      {"urdf-tracking", Config()
                            .set("urdf", std::string(TVSOLVE_SOURCE_DIR) + "/models/iiwa7.urdf")
                            .set("limits", "damp")
                            .set("centring", "0.1")
                            .set("velocity_limits", "false"), false, 1.0},
#endif
      {"stewart-cylinder", Config().set("orientation", "held"), false},
      {"stewart-cylinder", Config().set("orientation", "free"), false},
  };
  for (const char* arm : {"puma560-tricuspid", "panda-clover", "serial-butterfly"})
    for (const bool velocity : {false, true}) cases.push_back({arm, {}, velocity});
  return cases;
}

// Watches the allocation counter from one sample to the next: counting
// starts at sample 0, and the first later sample whose interval allocated is
// remembered. It allocates nothing itself.
// It stops at the last sample, before the run's closing summary text.
class AllocationProbe final : public Observer {
 public:
  void on_start(const Problem&, const SimulateOptions& options) override {
    last_sample_ = options.sample_count() - 1;
  }
  void on_sample(const Sample& sample, const Eigen::VectorXd&) override {
    if (sample.k == 0) {
      allocation_counter::start();
      return;
    }
    const allocation_counter::Counts now = allocation_counter::peek();
    if (first_allocating_sample < 0 && (now.allocations > 0 || now.deallocations > 0)) {
      first_allocating_sample = sample.k;
      counts = now;
    }
    ++intervals;
    if (sample.k == last_sample_) allocation_counter::stop();
  }
  long intervals = 0;
  long first_allocating_sample = -1;
  allocation_counter::Counts counts;

 private:
  long last_sample_ = 0;
};

// The rules of the common form (NRI, ZNN, ZDT, MNI, NSN and any other
// CommonFormStepper registered): what the claim is about. A stepper that
// hands the step to an outside solver (the `ceres` stepper: Ceres allocates
// its problem and its workspaces inside every Solve) is not.
std::vector<std::string> common_form_rules(const Plugins& plugins) {
  std::vector<std::string> rules;
  for (const std::string& name : plugins.steppers.names()) {
    const auto stepper = plugins.stepper(name, {}, "cod");
    if (dynamic_cast<const CommonFormStepper*>(stepper.get()) != nullptr) rules.push_back(name);
  }
  return rules;
}

std::unique_ptr<Formulation> formulation_for(const Case& c, const Problem& problem) {
  if (!c.velocity_level) return std::make_unique<PositionLevel>(problem);
  return std::make_unique<VelocityLevel>(dynamic_cast<const PositionTrackingProblem&>(problem));
}

// The dense backends: the hot path this checks. The sparse ones (cg, cholmod, spqr) take a
// dense J by making it sparse, and CHOLMOD and SPQR allocate their factors, at every sample.
std::vector<std::string> dense_backend_names() {
  BackendRegistry dense{"backend"};
  register_dense_backends(dense);
  return dense.names();
}

double span_of(const Case& c) {
  if (c.tf > 0) return c.tf;
  const Schema& schema = builtin_plugins().problems.schema(c.problem);
  return schema.find("T") ? std::stod(schema.find("T")->default_text) : 10.0;
}

}  // namespace

TEST_CASE("allocations: no simulate() sample after the first allocates, for every dense "
          "problem, backend and rule") {
  const Plugins& plugins = builtin_plugins();
  for (const Case& c : dense_cases()) DYNAMIC_SECTION(describe(c)) {
    for (const std::string& backend_name : dense_backend_names()) {
      const BackendMaker backend = plugins.backend(backend_name);
      const auto problem = plugins.problem(c.problem, c.settings, backend);
      for (const std::string& rule : common_form_rules(plugins)) {
        const auto stepper = plugins.steppers.create(rule, {}, backend);
        const auto formulation = formulation_for(c, *problem);
        // Random noise on top of a constant, so that the disturbance is exercised too.
        const auto noise = plugins.disturbance_sum({"constant:0.5", "uniform:0,0.5"}, 7);
        SimulateOptions options;
        options.dt = c.dt;
        options.tf = span_of(c);
        AllocationProbe probe;
        const Result result = simulate(*formulation, *stepper, *noise,
                                       problem->default_initial_state(), options, {&probe});
        allocation_counter::stop();
        INFO(rule << ", backend " << backend_name << ": "
                         << result.summary.brief_report());
        // A run that stopped at once would prove nothing.
        CHECK(probe.intervals >= std::min(10L, options.sample_count() - 1));
        INFO("first allocating sample " << probe.first_allocating_sample << ": "
                                        << probe.counts.allocations << " allocations, "
                                        << probe.counts.deallocations << " frees");
        // A run that stops early (a joint limit blocks the path) writes its message in its
        // last interval; no other may allocate.
        const bool stop_message = result.summary.status != RunStatus::Completed &&
                                  probe.first_allocating_sample == result.summary.samples - 1;
        CHECK((probe.first_allocating_sample == -1 || stop_message));
      }
    }
  }
}

// Small instances of every registered problem, by name. A problem registered without one here
// fails the test below, so that a new problem cannot escape the allocation check.
std::vector<std::pair<std::string, Config>> small_instances() {
  return {
      {"bratu", Config().set("n", 100.0)},
      {"bratu-classic", Config().set("n", 49.0)},
      {"grid-linear", Config().set("n", 100.0)},
      {"grid-linear", Config().set("n", 125.0).set("dim", 3.0).set("kind", "laplacian")},
      {"lyapunov", {}},
      {"matrix-inverse", {}},
      {"matrix-inverse", Config().set("family", "random").set("n", 5.0)},
      {"matrix-sqrt", {}},
      {"panda-clover", {}},
      {"paper-linear", {}},
      {"pseudo-inverse", {}},
      {"pseudo-inverse", Config().set("m", 5.0).set("n", 3.0)},
      {"puma560-tricuspid", {}},
      {"qp", {}},
      {"random-smooth", {}},
      {"rotation2x2", {}},
      {"serial-butterfly", {}},
      {"stewart-cylinder", Config().set("orientation", "held")},
      {"stewart-cylinder", Config().set("orientation", "free")},
      {"sylvester", {}},
      {"urdf-tracking", Config()
                            .set("urdf", std::string(TVSOLVE_SOURCE_DIR) + "/models/ur5.urdf")
                            .set("home", "0,-1.2,1.5,-1.9,-1.57,0")
                            .set("task", "pose")},
      {"urdf-tracking", Config()
                            .set("urdf", std::string(TVSOLVE_SOURCE_DIR) + "/models/iiwa7.urdf")
                            .set("home", "0,0.5,0,-1.2,0,0.8,0")},
  };
}

// The problem's own evaluation (f, J and f_t into a reused Evaluation), dense or sparse,
// apart from any backend: the part of a sample every backend pays for.
TEST_CASE("allocations: every registered problem evaluates without allocating after the first") {
  const Plugins& plugins = builtin_plugins();
  const auto instances = small_instances();
  for (const std::string& name : plugins.problems.names()) {
    INFO("problem " << name);
    CHECK(std::any_of(instances.begin(), instances.end(),
                      [&](const auto& instance) { return instance.first == name; }));
  }
  for (const auto& [name, settings] : instances) {
    if (!plugins.problems.contains(name)) continue;  // an optional layer not built
    Case c{name, settings};
    DYNAMIC_SECTION(describe(c)) {
      const auto problem = plugins.problem(name, settings, plugins.backend("cod"));
      Evaluation out;
      prepare_evaluation(*problem, out);
      const Eigen::VectorXd x = problem->default_initial_state();
      const EvalRequest all{true, true};
      problem->evaluate(x, 0.1, all, out);
      REQUIRE_FALSE(out.failed);
      allocation_counter::start();
      for (int k = 1; k <= 5; ++k) problem->evaluate(x, 0.1 + 0.01 * k, all, out);
      const allocation_counter::Counts counts = allocation_counter::stop();
      CHECK_FALSE(out.failed);
      CHECK(counts.allocations == 0);
      CHECK(counts.deallocations == 0);
    }
  }
}

TEST_CASE("allocations: a dense step allocates nothing after the first, at any size") {
  const Plugins& plugins = builtin_plugins();
  struct Size {
    int m, n;
  };
  for (const Size size : {Size{10, 11}, Size{3, 6}, Size{7, 3}, Size{200, 201}, Size{400, 401}}) {
    const PaperLinearSystem problem(size.m, size.n);
    const Eigen::VectorXd noise = Eigen::VectorXd::Constant(size.m, 0.1);
    for (const std::string& backend : dense_backend_names()) {
      // svd at 400 x 401 takes seconds per step; 200 x 201 shows the same code.
      if (backend == "svd" && size.m > 200) continue;
      for (const std::string& rule : common_form_rules(plugins)) {
        const auto stepper = plugins.stepper(rule, {}, backend);
        stepper->reset(problem, problem.default_initial_state());
        stepper->step(0.5, 0.01, noise);
        allocation_counter::start();
        for (int k = 1; k <= 3; ++k) stepper->step(0.5 + 0.01 * k, 0.01, noise);
        const allocation_counter::Counts counts = allocation_counter::stop();
        INFO(size.m << " x " << size.n << ", " << rule << ", backend " << backend);
        CHECK(counts.allocations == 0);
        CHECK(counts.deallocations == 0);
      }
    }
  }
}

#ifdef TVSOLVE_HAVE_URDF
// The real-time example's own tick (examples/realtime_tick.hpp): after the
// first, 2000 ticks of MNI on the UR5's pose task under noise, at 1 kHz.
TEST_CASE("allocations: the real-time loop's tick allocates nothing (examples/realtime_loop)") {
  realtime::TrackerSetup setup;
  setup.urdf = std::string(TVSOLVE_SOURCE_DIR) + "/models/ur5.urdf";
  realtime::Tracker tracker(builtin_plugins(), setup);
  double error = tracker.tick(0);
  allocation_counter::start();
  for (long k = 1; k <= 2000; ++k) error = tracker.tick(k);
  const allocation_counter::Counts counts = allocation_counter::stop();
  CHECK(counts.allocations == 0);
  CHECK(counts.deallocations == 0);
  // It tracked: the pose error stays at the noise's Δ·ω scale (the circle is 5 cm).
  CHECK(error < 1e-2);
}
#endif

TEST_CASE("allocations: the five rules of the seeds are all checked") {
  const std::vector<std::string> rules = common_form_rules(builtin_plugins());
  for (const char* rule : {"nri", "znn", "zdt", "mni", "nsn"})
    CHECK(std::find(rules.begin(), rules.end(), rule) != rules.end());
}

TEST_CASE("allocations: the counter sees malloc and operator new") {
  allocation_counter::start();
  Eigen::VectorXd v(100);  // Eigen: malloc
  v.setZero();
  auto p = std::make_unique<double>(1.0);  // operator new
  const allocation_counter::Counts counts = allocation_counter::stop();
  CHECK(counts.allocations == 2);
  CHECK(v.sum() + *p == 1.0);
}
