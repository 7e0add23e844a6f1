// Running out of memory is its own status, naming what ran out: a std::bad_alloc inside a run
// (a problem's evaluation, any backend's Eigen arrays) and a backend's own out-of-memory status
// (SuiteSparse's, PETSc's) end the run as out-of-memory (exit 8) with the samples so far; one
// while the run is made is one line with exit 8. Never "singular", never "std::bad_alloc" alone.
#include "tvsolve/builtin.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"

#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <new>
#include <string>

using namespace tvsolve;

namespace {

// A 2x2 problem whose evaluation cannot allocate from t = 0.5 on.
FunctionLinearProblem starving_problem() {
  auto P = [](double t) -> Eigen::MatrixXd {
    if (t >= 0.5) throw std::bad_alloc();
    return Eigen::MatrixXd::Identity(2, 2) * (2 + t);
  };
  auto q = [](double t) -> Eigen::VectorXd { return Eigen::VectorXd::Constant(2, 1 + t); };
  auto zero_m = [](double) -> Eigen::MatrixXd { return Eigen::MatrixXd::Zero(2, 2); };
  auto zero_v = [](double) -> Eigen::VectorXd { return Eigen::VectorXd::Zero(2); };
  return FunctionLinearProblem("starving", 2, 2, P, q, zero_m, zero_v);
}

// A backend whose factorization reports what SuiteSparse's and PETSc's do when memory runs out.
class StarvedBackend final : public PseudoInverse {
 public:
  std::string name() const override { return "starved"; }
  FactorStatus factorize(const Eigen::MatrixXd&) override {
    message_ = "starved: the factor of a 2 x 2 J";
    return status_ = FactorStatus::OutOfMemory;
  }
  SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> dx) override {
    dx.setZero();
    return {};
  }
};

}  // namespace

TEST_CASE("out of memory: a bad_alloc in the update ends the run as out-of-memory, its samples "
          "kept",
          "[simulate][out-of-memory]") {
  const FunctionLinearProblem problem = starving_problem();
  SimulateOptions o;
  o.tf = 1.0;
  for (const std::string name : {"nri", "mni", "znn"}) {
    INFO(name);
    auto stepper = builtin_plugins().stepper(name);
    const Result r =
        simulate(problem, *stepper, *make_zero_disturbance(), Eigen::VectorXd::Zero(2), o);
    CHECK(r.summary.status == RunStatus::OutOfMemory);
    CHECK(to_string(r.summary.status) == std::string("out-of-memory"));
    CHECK(process_exit_code(r.summary.status) == 8);
    CHECK_THAT(r.summary.message,
               Catch::Contains("out of memory (std::bad_alloc) in the update (stepper " + name +
                               ", backend cod, problem starving with 2 unknowns) at k = 50"));
    CHECK(r.trace.size() == 50);  // t = 0, ..., 0.49: the samples before it ran out
  }
}

TEST_CASE("out of memory: a backend's out-of-memory status is the run's status, with its message",
          "[simulate][out-of-memory]") {
  Plugins plugins = builtin_plugins();
  plugins.backends.add("starved", "reports out of memory", Schema(),
                       [](const Settings&) -> std::unique_ptr<PseudoInverse> {
                         return std::make_unique<StarvedBackend>();
                       });
  RunSpec spec;
  spec.problem = "rotation2x2";
  spec.stepper = "nri";
  spec.backend = "starved";
  spec.options.tf = 1;
  const Result r = run(plugins, spec);
  CHECK(r.summary.status == RunStatus::OutOfMemory);
  CHECK_THAT(r.summary.message, Catch::Contains("starved: the factor of a 2 x 2 J"));
  CHECK(std::string(to_string(FactorStatus::OutOfMemory)) == "out of memory");
}

// Not under AddressSanitizer, whose shadow memory cannot be mapped under `ulimit -v`: the
// tool would abort before its first line (the normal build runs this case).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TVSOLVE_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define TVSOLVE_TEST_UNDER_ASAN 1
#endif

#if defined(TVSOLVE_HAVE_SUITESPARSE) && !defined(TVSOLVE_TEST_UNDER_ASAN)
TEST_CASE("out of memory: spqr and cg under a memory limit end with exit 8, naming what ran out",
          "[cli][out-of-memory]") {
  using tvsolve_test::run_cli;
  // 1.5 GB of address space: spqr's QR of a 10^6-unknown grid does not fit.
  const auto spqr = run_cli("run --problem grid-linear --set n=1000000 --backend spqr --tf 0.02",
                            "ulimit -v 1500000;");
  CHECK(spqr.code == 8);
  CHECK_THAT(spqr.text, Catch::Contains("out-of-memory") && Catch::Contains("spqr"));
  CHECK_THAT(spqr.text, !Catch::Contains("singular"));
  // 2·10^7 unknowns: the problem itself does not fit, which the line says.
  const auto cg = run_cli("run --problem grid-linear --set n=20000000 --backend cg --tf 0.02",
                          "ulimit -v 1500000;");
  CHECK(cg.code == 8);
  CHECK_THAT(cg.text, Catch::StartsWith("tvsolve: error: out of memory") &&
                          Catch::Contains("grid-linear"));
}
#endif
