// A stepper and a backend of a user's own, registered in a copy of the
// built-in plugin set, reach `run`, the studies and the reproductions — and,
// being MNI and COD under other names, give bit for bit the built-in numbers.
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/experiments/table1.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <new>
#include <stdexcept>

namespace {

using namespace tvsolve;

std::atomic<long> g_factorizations{0};  // by the user's backend
std::atomic<long> g_steps{0};           // by the user's stepper

// The registered "cod", counting its factorizations.
class CountingBackend final : public PseudoInverse {
 public:
  explicit CountingBackend(std::unique_ptr<PseudoInverse> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return "counting-cod"; }
  bool accepts(JacobianStorage storage, Eigen::Index rows, Eigen::Index cols,
               std::string* why) const override {
    return inner_->accepts(storage, rows, cols, why);
  }
  FactorStatus factorize(const Eigen::MatrixXd& J) override {
    ++g_factorizations;
    status_ = inner_->factorize(J);
    message_ = inner_->message();
    return status_;
  }
  using PseudoInverse::factorize;
  SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                    Eigen::Ref<Eigen::VectorXd> dx) override {
    return inner_->solve(r, dx);
  }
  int rank() const override { return inner_->rank(); }

 private:
  std::unique_ptr<PseudoInverse> inner_;
};

// MNI behind the Stepper interface, under another name, counting its steps.
class WrappedMni final : public Stepper {
 public:
  WrappedMni(std::unique_ptr<PseudoInverse> backend, double theta)
      : inner_(std::move(backend), MniOptions{theta}) {}
  std::string name() const override { return "my-mni"; }
  std::string backend_name() const override { return inner_.backend_name(); }
  StepReport step(double t_k, double dt, const Eigen::Ref<const Eigen::VectorXd>& d) override {
    ++g_steps;
    return inner_.step(t_k, dt, d);
  }
  double residual_norm(double t) override { return inner_.residual_norm(t); }
  const Eigen::VectorXd& x() const override { return inner_.x(); }
  long steps() const override { return inner_.steps(); }
  StepperState save() const override { return inner_.save(); }
  void restore(const StepperState& state) override { inner_.restore(state); }

 protected:
  // The run's workspace goes on to the inner rule, which evaluates with it.
  void bind(const Problem& problem, const Eigen::VectorXd& x0,
            std::shared_ptr<ProblemWorkspace> workspace) override {
    inner_.reset(problem, x0, std::move(workspace));
  }

 private:
  Mni inner_;
};

// The built-in set plus the two, as a user would make it.
Plugins user_plugins() {
  Plugins p = builtin_plugins();
  // A maker owns what it needs: no pointer into a plugin set.
  const BackendMaker cod = builtin_plugins().backend("cod");
  p.backends.add("counting-cod", "cod, counting its factorizations", Schema(),
                 [cod](const Settings&) { return std::make_unique<CountingBackend>(cod()); });
  p.steppers.add("my-mni", "MNI wrapped by a user",
                 Schema().real("theta", 0.25, "integral gain", Range::open(0.0, 1.0)),
                 [](const Settings& s, const BackendMaker& backend) -> std::unique_ptr<Stepper> {
                   return std::make_unique<WrappedMni>(backend(), s.real("theta"));
                 });
  return p;
}

}  // namespace

TEST_CASE("a user's stepper and backend reach tvsolve::run", "[plugins][user]") {
  const Plugins plugins = user_plugins();
  RunSpec spec;
  spec.options.tf = 3.0;
  spec.noise = {"constant:200"};
  const Result builtin = tvsolve::run(plugins, spec);
  spec.stepper = "my-mni";
  spec.backend = "counting-cod";
  const long steps = g_steps, factorizations = g_factorizations;
  const Result user = tvsolve::run(plugins, spec);
  CHECK(g_steps - steps == user.summary.steps);
  CHECK(g_factorizations - factorizations == user.summary.steps);
  CHECK(user.summary.stepper == "my-mni");
  CHECK(user.summary.mssre == builtin.summary.mssre);
  REQUIRE(user.trace.size() == builtin.trace.size());
  for (std::size_t k = 0; k < user.trace.size(); ++k)
    CHECK(user.trace[k].residual == builtin.trace[k].residual);
  // The built-in set itself is untouched.
  CHECK_FALSE(builtin_plugins().steppers.contains("my-mni"));
}

TEST_CASE("a user's stepper and backend reach the studies", "[plugins][user][study]") {
  const Plugins plugins = user_plugins();
  experiments::OrderStudyOptions o;
  o.run.options.tf = 4.0;
  o.count = 5;
  o.steppers = {"mni"};
  const auto builtin = experiments::compute_order_study(plugins, o);
  o.steppers = {"my-mni"};
  o.run.backend = "counting-cod";
  const long steps = g_steps;
  const auto user = experiments::compute_order_study(plugins, o);
  CHECK(g_steps > steps);
  CHECK(user.series.front().label == "my-mni (theta = 0.25)");
  CHECK(user.series.front().mssre == builtin.series.front().mssre);
  CHECK(experiments::assess_study(user).front().fit.slope ==
        experiments::assess_study(builtin).front().fit.slope);
}

TEST_CASE("a user's stepper takes Table I's MNI row, and a new row is one line",
          "[plugins][user][table1][long]") {
  const Plugins plugins = user_plugins();
  const experiments::Table1Results builtin = experiments::compute_table1(plugins);
  experiments::Table1Options o;
  o.methods[0].stepper = "my-mni";  // the paper's MNI row, run by the user's stepper
  o.backend = "counting-cod";
  o.methods.push_back({"mine", "my-mni"});  // and a row of its own
  const long factorizations = g_factorizations;
  const experiments::Table1Results user = experiments::compute_table1(plugins, o);
  CHECK(g_factorizations > factorizations);
  for (std::size_t d = 0; d < 2; ++d)
    for (const auto& noise : o.noises) {
      CHECK(user.cell(d, "MNI", noise.key).mssre(o.well_conditioned) ==
            builtin.cell(d, "MNI", noise.key).mssre(o.well_conditioned));
      CHECK(user.cell(d, "mine", noise.key).mssre(o.steady_state) ==
            builtin.cell(d, "MNI", noise.key).mssre(o.steady_state));
    }
  const auto builtin_claims = experiments::assess_table1(builtin);
  const auto user_claims = experiments::assess_table1(user);
  REQUIRE(user_claims.size() == builtin_claims.size());
  for (std::size_t i = 0; i < user_claims.size(); ++i)
    if (user_claims[i].key != "actpu") {
      INFO("claim " << user_claims[i].key << ": " << user_claims[i].ours << " vs "
                    << builtin_claims[i].ours);
      CHECK(user_claims[i].verdict == builtin_claims[i].verdict);
    }
  const auto report = experiments::render_table1(user, user_claims);
  CHECK_THAT(report.markdown, Catch::Contains("| 0.01 | mine |") && Catch::Contains("paper n/a"));
  CHECK_THAT(report.csv, Catch::Contains("0.01,my-mni,zero,"));

  o.methods = {{"MNI", "mni"}, {"NRI", "nri"}};  // without the paper's ZNN: refused, by name
  CHECK_THROWS_WITH(experiments::compute_table1(plugins, o), Catch::Contains("'ZNN'"));
}

TEST_CASE("a user's stepper takes PUMA 560's MNI row", "[plugins][user][puma560]") {
  const Plugins plugins = user_plugins();
  experiments::Puma560Options o;
  o.scales = {1e-3, 1.0};
  const auto builtin = experiments::compute_puma560(plugins, o);
  o.methods[0].stepper = "my-mni";
  o.backend = "counting-cod";
  const auto user = experiments::compute_puma560(plugins, o);
  using experiments::Level;
  for (Level level : experiments::kPumaLevels)
    for (const auto& noise : o.noises)
      CHECK(experiments::max_error(user.run(level, "MNI", noise.key), 0, o.duration) ==
            experiments::max_error(builtin.run(level, "MNI", noise.key), 0, o.duration));
  CHECK(user.sweep == builtin.sweep);
}

TEST_CASE("a backend maker, and a problem that keeps one, outlive their plugin set",
          "[plugins][user][lifetimes]") {
  // The set lives in storage of the test's own, so that after it is destroyed another set can
  // take its place, with an impostor under the same name: a maker holding a pointer into the
  // first set would reach the second one ([basic.life]: such a pointer names the new object)
  // and make the impostor; one that owns its copies makes the counting backend still.
  alignas(Plugins) unsigned char storage[sizeof(Plugins)];
  Plugins* set = new (storage) Plugins(user_plugins());
  const BackendMaker maker = set->backend("counting-cod");
  const std::unique_ptr<Problem> stewart =
      set->problem("stewart-cylinder", Config(), set->backend("counting-cod"));
  const std::unique_ptr<Stepper> stepper = set->stepper("mni", {}, "counting-cod");
  set->~Plugins();
  set = new (storage) Plugins(builtin_plugins());
  set->backends.add("counting-cod", "an impostor", Schema(),
                    [](const Settings&) -> std::unique_ptr<PseudoInverse> {
                      throw std::logic_error("made from a plugin set that was destroyed");
                    });

  CHECK(maker()->name() == "counting-cod");
  // The Stewart problem's inner solve makes its backend at each run's workspace, after the
  // set is gone; its forward kinematics then factorize with the counting backend.
  const long factorizations = g_factorizations;
  SimulateOptions options;
  options.tf = 0.2;
  const auto noise = make_zero_disturbance();
  const Result result = simulate(*stewart, *stepper, *noise, stewart->default_initial_state(),
                                 options);
  CHECK(result.summary.status == RunStatus::Completed);
  CHECK(result.summary.backend == "counting-cod");
  // More than the outer rule's one per update: the inner Newton steps count too.
  CHECK(g_factorizations - factorizations > result.summary.steps);
  set->~Plugins();
}
