// Whole runs on the sparse path: every rule with every backend gives cod's
// trace on a small grid-linear, a pattern that changes mid-run is followed,
// runs are the same bit for bit on 1 and 2 threads, and the tool runs sparse
// problems, reports iterations and refuses what would not be sane.
#include "cli_runner.hpp"
#include "trace_difference.hpp"

#include "tvsolve/backends/sparse_backend.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/sparse.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/steppers/common_form.hpp"

#include <catch2/catch.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace tvsolve;

namespace {

const Plugins& plugins() { return builtin_plugins(); }

Config tight(const std::string& backend) {
  if (backend == "petsc") return Config().set("tolerance", 1e-13);
  return backend == "cg" ? Config().set("tolerance", 1e-14).set("max_iterations", 5000) : Config();
}

Result run(const Problem& problem, const std::string& stepper, const std::string& backend,
           double tf = 1.0, const std::vector<Observer*>& observers = {}) {
  auto s = plugins().stepper(stepper, {}, backend, tight(backend));
  const auto noise = plugins().disturbance("constant:1", 1);
  SimulateOptions o;
  o.tf = tf;
  o.dt = 0.01;
  return simulate(problem, *s, *noise, problem.default_initial_state(), o, observers);
}

using tvsolve_test::largest_relative_difference;

// grid-linear whose J gains one entry at t >= 0.5 (with f to match): a
// pattern change in the middle of a run.
class GrowingPattern final : public Problem {
 public:
  GrowingPattern() : inner_(GridLinearOptions{100, 2, GridKind::Well, 0, 0.5, 3}) {}
  std::string name() const override { return "growing-pattern"; }
  int rows() const override { return inner_.rows(); }
  int cols() const override { return inner_.cols(); }
  JacobianStorage storage() const override { return JacobianStorage::Sparse; }
  Eigen::SparseMatrix<double> jacobian_pattern() const override { return inner_.jacobian_pattern(); }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override { return inner_.make_workspace(); }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, double t, const EvalRequest& request,
                Evaluation& out) const override {
    if (out.J_f_x_sparse.nonZeros() != pattern_nonzeros()) out.J_f_x_sparse = inner_.jacobian_pattern();
    inner_.evaluate(x, t, request, out);
    if (t < 0.5) return;
    out.f[0] += kCoupling * x[cols() - 1];
    out.J_f_x_sparse.coeffRef(0, cols() - 1) = kCoupling;  // inserts: J is left uncompressed
  }

 private:
  long pattern_nonzeros() const { return inner_.nonzeros(); }
  static constexpr double kCoupling = 0.3;
  GridLinearSystem inner_;
};

}  // namespace

TEST_CASE("every rule with every backend gives cod's trace on a small grid-linear",
          "[sparse][simulate]") {
  for (const auto& config : {Config().set("n", 64), Config().set("n", 84).set("kind", "laplacian"),
                             Config().set("n", 64).set("ratio", 1.0)}) {
    const auto problem = plugins().problem("grid-linear", config);
    for (const std::string stepper : {"nri", "znn", "zdt", "mni", "nsn"}) {
      const Result reference = run(*problem, stepper, "cod");
      REQUIRE(reference.summary.status == RunStatus::Completed);
      for (const std::string& backend : plugins().backends.names()) {
        if (backend == "cod" || backend == "dls") continue;  // dls is not J^+
        INFO(problem->name() << ", " << stepper << " with " << backend);
        const Result r = run(*problem, stepper, backend);
        CHECK(r.summary.status == RunStatus::Completed);
        CHECK(largest_relative_difference(r, reference) < 1e-9);
        if (backend == "cg") CHECK(r.summary.solver_iterations > 0);
      }
    }
  }
}

TEST_CASE("a pattern that changes mid-run is analyzed again, never mis-solved", "[sparse][simulate]") {
  const GrowingPattern problem;
  const Result reference = run(problem, "mni", "cod");
  REQUIRE(reference.summary.status == RunStatus::Completed);
  for (const std::string& backend : plugins().backends.names()) {
    auto stepper = plugins().stepper("mni", {}, backend, tight(backend));
    auto* common = dynamic_cast<CommonFormStepper*>(stepper.get());
    REQUIRE(common);
    const auto* sparse = dynamic_cast<const SparseBackend*>(&common->backend());
    if (!sparse) continue;
    INFO(backend);
    const auto noise = plugins().disturbance("constant:1", 1);
    SimulateOptions o;
    o.tf = 1.0;
    const Result r = simulate(problem, *stepper, *noise, problem.default_initial_state(), o);
    CHECK(r.summary.status == RunStatus::Completed);
    CHECK(largest_relative_difference(r, reference) < 1e-9);
    CHECK(sparse->analyses() == 2);
  }
}

TEST_CASE("bratu runs to its manufactured solution with the sparse backends", "[sparse][simulate]") {
  const auto problem = plugins().problem("bratu", Config().set("n", 400));
  for (const std::string& backend : plugins().backends.names()) {
    // cod, and the sparse backends (the other dense ones are slow at 400 x 400, not different).
    if (backend != "cod" && !dynamic_cast<SparseBackend*>(plugins().backends.create(backend, {}).get()))
      continue;
    // ZNN with eta = 1 follows u*(t) to O(dt^2) from the first samples on.
    auto stepper = plugins().stepper("znn", Config().set("eta", 1.0), backend,
                                     backend == "cg" ? Config().set("max_iterations", 5000)
                                                     : Config());
    SimulateOptions o;
    o.tf = 0.3;
    const auto zero = plugins().disturbance_sum({}, 1);
    const Result r = simulate(*problem, *stepper, *zero, problem->default_initial_state(), o);
    INFO(backend << ": " << r.summary.message);
    CHECK(r.summary.status == RunStatus::Completed);
    CHECK(r.trace.back().residual < 1e-3 * r.trace.front().residual);
  }
}

TEST_CASE("a sparse run is the same, bit for bit, on 1 and 2 threads", "[sparse][simulate][openmp][parallel]") {
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  const auto problem = plugins().problem("grid-linear", Config().set("n", 40000));
  for (const std::string& backend : plugins().backends.names()) {
    if (!dynamic_cast<SparseBackend*>(plugins().backends.create(backend, {}).get())) continue;
    INFO(backend);
    omp_set_num_threads(1);
    const Result one = run(*problem, "zdt", backend, 0.05);
    omp_set_num_threads(2);
    const Result two = run(*problem, "zdt", backend, 0.05);
    REQUIRE(one.trace.size() == two.trace.size());
    for (std::size_t k = 0; k < one.trace.size(); ++k) {
      CHECK(one.trace[k].residual == two.trace[k].residual);
      CHECK(one.trace[k].iterations == two.trace[k].iterations);
    }
    CHECK(one.x_final == two.x_final);
  }
  omp_set_num_threads(threads);
#else
  WARN("built without OpenMP: one thread only");
#endif
}

TEST_CASE("tvsolve run solves a sparse problem and reports the iterations", "[sparse][cli]") {
  const std::string trace = "sparse_cli_trace.csv";
  const auto out = tvsolve_test::run_cli(
      "run --problem grid-linear --set n=2000 --set kind=well --backend cg --stepper mni "
      "--noise constant:1 --dt 0.01 --tf 0.2 --trace " + trace);
  INFO(out.text);
  CHECK(out.code == 0);
  CHECK_THAT(out.text, Catch::Contains("MSSRE") && Catch::Contains("ACTPU") &&
                           Catch::Contains("solver iterations") && Catch::Contains("per update"));
  std::ifstream in(trace);
  std::string header, row;
  std::getline(in, header);
  CHECK(header == "k,t,residual,iterations");
  std::getline(in, row);
  CHECK(std::stoi(row.substr(row.rfind(',') + 1)) > 0);
  std::remove(trace.c_str());
}

TEST_CASE("tvsolve run refuses what the sparse path cannot do sanely", "[sparse][cli][bad-input]") {
  for (const auto& [args, message] : std::initializer_list<std::pair<const char*, const char*>>{
           {"run --problem grid-linear --set n=40000 --trace x.csv --trace-state",
            "trace-state writes the 40000 entries"},
           {"run --problem grid-linear --set n=4000 --backend cod", "densifies a sparse J of at most 1e6"},
           {"run --problem grid-linear --set n=1000000000", "would need about"},
           {"run --problem grid-linear --backend cg --set preconditioner=ilu", "preconditioner"}}) {
    INFO(args);
    const auto out = tvsolve_test::run_cli(args);
    CHECK(out.code == 2);
    CHECK_THAT(out.text, Catch::Contains(message));
    CHECK(std::count(out.text.begin(), out.text.end(), '\n') == 1);
  }
  CHECK_FALSE(std::ifstream("x.csv").good());
}

TEST_CASE("a run's progress line shows the residual and the iterations", "[sparse][report]") {
  const auto problem = plugins().problem("grid-linear", Config().set("n", 100));
  // Records each sample's detail, as RunProgress draws it after the count.
  struct Details final : Observer {
    std::vector<std::string> lines;
    void on_sample(const Sample& sample, const Eigen::VectorXd&) override {
      lines.push_back(report::run_progress_detail(sample));
    }
  } details;
  report::RunProgress silent("run", /*enabled=*/false);  // off a terminal: draws nothing
  const Result result = run(*problem, "mni", "cg", 0.1, {&details, &silent});
  REQUIRE(details.lines.size() == 10);
  CHECK_THAT(details.lines[3], Catch::StartsWith("res ") &&
                                   Catch::EndsWith(std::to_string(result.trace[3].iterations) +
                                                   " iter"));
  const Sample dense_sample{7, 0.5, 0.25};  // a backend that reports no iterations shows none
  CHECK(report::run_progress_detail(dense_sample) == "res 2.50e-01");
}
