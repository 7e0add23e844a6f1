// The sparse seam and backends beyond what the conformance suite checks of
// every backend: agreement with cod on the sparse families' Jacobians, one
// analysis per pattern (per backend, and shared through a plugin set), a
// pattern that changes, warm starts and the lagged preconditioner, what each
// backend refuses, and the dense backends' densifying.
#include "tvsolve/backends/sparse.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/problems/sparse.hpp"
#include "tvsolve/simulate.hpp"
#ifdef TVSOLVE_HAVE_SUITESPARSE
#include "tvsolve/backends/suitesparse.hpp"
#endif

#include <catch2/catch.hpp>

#include <random>

using namespace tvsolve;
using Eigen::MatrixXd;
using Eigen::SparseMatrix;
using Eigen::VectorXd;

namespace {

const Plugins& plugins() { return builtin_plugins(); }

// The sparse backends of this build, made tight enough to compare with cod
// at 1e-9 (cg stops on its tolerance).
std::vector<std::string> sparse_backend_names() {
  std::vector<std::string> out;
  for (const std::string& name : plugins().backends.names())
    if (dynamic_cast<SparseBackend*>(plugins().backends.create(name, {}).get())) out.push_back(name);
  return out;
}

std::unique_ptr<PseudoInverse> make(const std::string& name) {
  Config config;
  if (name == "cg") config.set("tolerance", 1e-13).set("max_iterations", 5000);
  if (name == "petsc") config.set("tolerance", 1e-13);
  return plugins().backends.create(name, config);
}

SparseMatrix<double> jacobian_of(const std::string& problem_name, Config config, double t) {
  const auto problem = plugins().problem(problem_name, config);
  Evaluation eval;
  prepare_evaluation(*problem, eval);
  EvalRequest request;
  request.jacobian = true;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  VectorXd x(problem->cols());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = 0.3 * normal(rng);
  problem->evaluate(x, t, request, eval);
  return eval.J_f_x_sparse;
}

VectorXd reference(const SparseMatrix<double>& J, const VectorXd& r) {
  return Eigen::CompleteOrthogonalDecomposition<MatrixXd>(MatrixXd(J)).solve(r);
}

VectorXd random_vector(Eigen::Index size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  VectorXd v(size);
  for (Eigen::Index i = 0; i < size; ++i) v[i] = normal(rng);
  return v;
}

double relative_error(const VectorXd& a, const VectorXd& b) { return (a - b).norm() / b.norm(); }

const SparseBackend& as_sparse(const PseudoInverse& backend) {
  const auto* sparse = dynamic_cast<const SparseBackend*>(&backend);
  REQUIRE(sparse != nullptr);
  return *sparse;
}

}  // namespace

TEST_CASE("sparse backends agree with cod on the sparse families' Jacobians", "[sparse][backend]") {
  struct Case {
    std::string problem;
    Config config;
  };
  const std::vector<Case> cases = {
      {"grid-linear", Config().set("n", 144)},
      {"grid-linear", Config().set("n", 144).set("ratio", 1.0)},
      {"grid-linear", Config().set("n", 125).set("dim", 3).set("m", 40)},
      {"grid-linear", Config().set("n", 144).set("kind", "laplacian")},
      {"bratu", Config().set("n", 100)}};
  for (const std::string& name : plugins().backends.names()) DYNAMIC_SECTION(name) {
    const auto backend = make(name);
    if (!backend->exact()) continue;  // dls: its own closed form, in the conformance suite
    for (const Case& c : cases) {
      const SparseMatrix<double> J = jacobian_of(c.problem, c.config, 0.8);
      // Wide J as it comes, and its transpose: a tall J's least-squares solution.
      for (const SparseMatrix<double>& A : {J, SparseMatrix<double>(J.transpose())}) {
        INFO(name << " on " << c.problem << ", " << A.rows() << " x " << A.cols());
        // petsc solves J Jᵀ y = r: wide J only, as its accepts() says.
        if (!backend->accepts(JacobianStorage::Sparse, A.rows(), A.cols(), nullptr)) continue;
        backend->analyze(A);
        REQUIRE(backend->factorize(A) == FactorStatus::Ok);
        const VectorXd r = random_vector(A.rows(), 11);
        VectorXd dx(A.cols());
        const SolveReport report = backend->solve(r, dx);
        CHECK(report.converged);
        CHECK(relative_error(dx, reference(A, r)) < 1e-9);
        if (backend->iterative()) CHECK(report.iterations > 0);
      }
    }
  }
}

TEST_CASE("a sparse backend analyzes a pattern once per backend, and once per plugin set",
          "[sparse][backend][analysis]") {
  const SparseMatrix<double> J = jacobian_of("grid-linear", Config().set("n", 400), 0.2);
  const SparseMatrix<double> J_later = jacobian_of("grid-linear", Config().set("n", 400), 0.9);
  for (const std::string& name : sparse_backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make(name);
    backend->analyze(J);
    backend->factorize(J);
    backend->analyze(J);  // a second run on the same pattern
    backend->factorize(J_later);
    CHECK(as_sparse(*backend).analyses() == 1);

    // Backends of one plugin set's maker share their analyses.
    Plugins set = plugins();
    set.analyses = std::make_shared<AnalysisCache>();
    const BackendMaker maker = set.backend(name, name == "cg" ? Config().set("tolerance", 1e-12) : Config());
    const auto first = maker(), second = maker();
    first->analyze(J);
    second->analyze(J);
    CHECK(as_sparse(*first).analyses() == 1);
    CHECK(as_sparse(*second).analyses() == 0);
    CHECK(set.analyses->analyses_made() == 1);
    CHECK(set.analyses->reuses() >= 1);
    // and answer alike.
    REQUIRE(first->factorize(J) == FactorStatus::Ok);
    REQUIRE(second->factorize(J) == FactorStatus::Ok);
    const VectorXd r = random_vector(J.rows(), 5);
    VectorXd a(J.cols()), b(J.cols());
    first->solve(r, a);
    second->solve(r, b);
    CHECK(a == b);
  }
}

TEST_CASE("a sparse backend given a J of another pattern analyzes it again and says so",
          "[sparse][backend][analysis]") {
  const SparseMatrix<double> A = jacobian_of("grid-linear", Config().set("n", 144), 0.5);
  SparseMatrix<double> B = A;
  B.insert(0, A.cols() - 1) = 0.25;  // one entry more, far from the others
  B.makeCompressed();
  for (const std::string& name : sparse_backend_names()) DYNAMIC_SECTION(name) {
    const auto backend = make(name);
    backend->analyze(A);
    for (const SparseMatrix<double>* J : {&A, static_cast<const SparseMatrix<double>*>(&B), &A}) {
      REQUIRE(backend->factorize(*J) == FactorStatus::Ok);
      const VectorXd r = random_vector(J->rows(), 9);
      VectorXd dx(J->cols());
      backend->solve(r, dx);
      CHECK(relative_error(dx, reference(*J, r)) < 1e-9);
    }
    CHECK_THAT(backend->message(), Catch::Contains("the pattern of J changed"));
    CHECK(as_sparse(*backend).analyses() == 2);  // A, B; A again from the cache
  }
}

TEST_CASE("cg warm-starts from the previous sample's solution", "[sparse][backend][cg]") {
  const auto problem = plugins().problem("grid-linear", Config().set("n", 10000));
  Evaluation eval;
  prepare_evaluation(*problem, eval);
  EvalRequest request;
  request.jacobian = true;
  const VectorXd x = VectorXd::Zero(problem->cols());
  const VectorXd r = random_vector(problem->rows(), 2);
  int later_iterations[2] = {0, 0};
  for (const bool warm : {true, false}) {
    auto cg = plugins().backends.create("cg", Config().set("warm_start", warm ? "true" : "false"));
    cg->analyze(eval.J_f_x_sparse);
    int later = 0;
    for (int k = 0; k < 4; ++k) {
      problem->evaluate(x, 0.01 * k, request, eval);
      REQUIRE(cg->factorize(eval.J_f_x_sparse) == FactorStatus::Ok);
      VectorXd dx(problem->cols());
      const SolveReport report = cg->solve(r, dx);
      REQUIRE(report.converged);
      CHECK(report.relative_residual <= 1e-8);
      if (k > 0) later += report.iterations;
    }
    later_iterations[warm ? 0 : 1] = later;
  }
  INFO("after the first sample: " << later_iterations[0] << " iterations warm, "
                                  << later_iterations[1] << " cold");
  CHECK(later_iterations[0] < later_iterations[1]);
}

TEST_CASE("cg's history of solves starts nearer than the previous y on a smooth right-hand side",
          "[sparse][backend][cg]") {
  // Constant noise: r_k changes smoothly from sample to sample, and a combination of the
  // last few r_i fits it far better than r_{k-1} alone (tvsolve/solve_history.hpp).
  const auto problem = plugins().problem("grid-linear", Config().set("n", 5000));
  const auto noise = plugins().disturbance("constant:1", 1);
  SimulateOptions o;
  o.tf = 0.5;
  const auto run = [&](int history) {
    auto stepper = plugins().stepper("mni", {}, "cg", Config().set("history", history));
    return simulate(*problem, *stepper, *noise, problem->default_initial_state(), o);
  };
  const Result projected = run(4), previous = run(0), one = run(1);
  REQUIRE(projected.summary.status == RunStatus::Completed);
  REQUIRE(previous.summary.status == RunStatus::Completed);
  INFO(projected.summary.solver_iterations << " iterations against "
                                           << previous.summary.solver_iterations);
  CHECK(projected.summary.solver_iterations < 0.75 * previous.summary.solver_iterations);
  double largest = 0;
  for (std::size_t k = 0; k < previous.trace.size(); ++k)
    largest = std::max(largest, std::abs(projected.trace[k].residual - previous.trace[k].residual) /
                                    previous.trace[k].residual);
  CHECK(largest < 1e-6);
  // history = 1 is the previous y scaled to fit r: no worse than taking it as it is.
  CHECK(one.summary.solver_iterations <= previous.summary.solver_iterations);
}

TEST_CASE("cg refuses a preconditioner or setting it cannot have", "[sparse][backend][cg][bad-input]") {
  CgOptions lagged;
  lagged.preconditioner = CgPreconditioner::Lagged;
  CHECK_THROWS_WITH(make_cg_pseudo_inverse(lagged, {}), Catch::Contains("not compiled in"));
  CgOptions bad;
  bad.tolerance = 0.0;
  CHECK_THROWS_WITH(make_cg_pseudo_inverse(bad), Catch::Contains("tolerance"));
  for (int history : {-1, CgOptions::kMaxHistory + 1}) {
    CgOptions h;
    h.history = history;
    CHECK_THROWS_WITH(make_cg_pseudo_inverse(h), Catch::Contains("history"));
  }
  CHECK_THROWS_WITH(plugins().backends.create("cg", Config().set("preconditioner", "ilu")),
                    Catch::Contains("preconditioner"));
}

TEST_CASE("cg does not report a step it did not converge to", "[sparse][backend][cg]") {
  // A J without full row rank and an r outside its range: J Jᵀ y = r has no solution.
  SparseMatrix<double> J(3, 4);
  J.insert(0, 0) = 1.0;
  J.insert(1, 1) = 1.0;
  J.insert(2, 0) = 1.0;
  J.makeCompressed();
  auto cg = plugins().backends.create("cg", Config().set("max_iterations", 50));
  REQUIRE(cg->factorize(J) == FactorStatus::Ok);
  VectorXd dx(4);
  const SolveReport report = cg->solve(VectorXd::Ones(3) + VectorXd::Unit(3, 0), dx);
  CHECK_FALSE(report.converged);
  CHECK(cg->rank() == -1);
  CHECK_THAT(cg->message(), Catch::Contains("above the tolerance"));
}

TEST_CASE("dense backends densify a small sparse J and refuse a large one at reset",
          "[sparse][backend][dense]") {
  const auto cod = plugins().backends.create("cod", {});
  std::string why;
  CHECK(cod->accepts(JacobianStorage::Sparse, 1000, 1000, &why));
  CHECK_FALSE(cod->accepts(JacobianStorage::Sparse, 1000, 1001, &why));
  CHECK_THAT(why, Catch::Contains("densifies a sparse J of at most 1e6 entries") &&
                      Catch::Contains("use a sparse backend"));
  const auto problem = plugins().problem("grid-linear", Config().set("n", 2000));
  auto stepper = plugins().stepper("nri", {}, "cod");
  CHECK_THROWS_WITH(stepper->reset(*problem, problem->default_initial_state()),
                    Catch::Contains("cannot serve problem") && Catch::Contains("MB"));
}

TEST_CASE("a plugin this build left out is named as not compiled in", "[sparse][registry]") {
  BackendRegistry registry("backend");
  registry.add_absent("spqr", "tvsolve was built without SuiteSparse");
  CHECK_FALSE(registry.contains("spqr"));
  CHECK(registry.names().empty());
  CHECK_THROWS_WITH(registry.create("spqr", {}),
                    Catch::Equals("backend 'spqr' is not compiled in: tvsolve was built without SuiteSparse"));
  CHECK_THROWS_WITH(registry.create("spqx", {}), Catch::Contains("unknown backend 'spqx'"));
  // A plugin of one's own may take the name.
  registry.add("spqr", "mine", Schema(), [](const Settings&) { return make_cg_pseudo_inverse(); });
  CHECK(registry.contains("spqr"));
  CHECK(registry.absent().empty());
}

#ifdef TVSOLVE_HAVE_SUITESPARSE
TEST_CASE("cg's lagged preconditioner serves many samples with one factorization",
          "[sparse][backend][cg]") {
  const auto problem = plugins().problem("grid-linear", Config().set("n", 20000).set("kind", "laplacian"));
  Evaluation eval;
  prepare_evaluation(*problem, eval);
  EvalRequest request;
  request.jacobian = true;
  CgOptions options;
  options.preconditioner = CgPreconditioner::Lagged;
  options.refresh_iterations = 8;
  auto cg = make_cg_pseudo_inverse(options, make_cholmod_normal_factor);
  cg->analyze(eval.J_f_x_sparse);
  const VectorXd x = VectorXd::Zero(problem->cols());
  const VectorXd r = random_vector(problem->rows(), 4);
  int total = 0;
  const int samples = 20;
  for (int k = 0; k < samples; ++k) {
    problem->evaluate(x, 0.01 * k, request, eval);
    REQUIRE(cg->factorize(eval.J_f_x_sparse) == FactorStatus::Ok);
    VectorXd dx(problem->cols());
    const SolveReport report = cg->solve(r, dx);
    REQUIRE(report.converged);
    total += report.iterations;
  }
  INFO(total << " iterations, " << cg->preconditioner_factorizations() << " factorizations");
  CHECK(cg->preconditioner_factorizations() >= 1);
  CHECK(cg->preconditioner_factorizations() < samples / 2);
  CHECK(total < samples * 10);
  // Unpreconditioned on this Laplacian-like J it takes far more.
  auto plain = plugins().backends.create("cg", Config().set("preconditioner", "none").set("max_iterations", 20000));
  REQUIRE(plain->factorize(eval.J_f_x_sparse) == FactorStatus::Ok);
  VectorXd dx(problem->cols());
  CHECK(plain->solve(r, dx).iterations > 100);
}

TEST_CASE("spqr and cholmod refuse a J without full rank, with the reason", "[sparse][backend]") {
  SparseMatrix<double> J(3, 5);
  J.insert(0, 0) = 1.0;
  J.insert(1, 1) = 2.0;
  J.insert(2, 0) = 3.0;  // row 2 = 3 · row 0
  J.makeCompressed();
  const auto spqr = plugins().backends.create("spqr", {});
  CHECK(spqr->factorize(J) == FactorStatus::Singular);
  CHECK(spqr->rank() == 2);
  CHECK_THAT(spqr->message(), Catch::Contains("rank-deficient"));
  const auto cholmod = plugins().backends.create("cholmod", {});
  CHECK(cholmod->factorize(J) == FactorStatus::Singular);
  CHECK_THAT(cholmod->message(), Catch::Contains("not positive definite") || Catch::Contains("ill-conditioned"));
  // Damped, cholmod answers: J^T (J J^T + lambda^2 I)^-1 r.
  const auto damped = plugins().backends.create("cholmod", Config().set("damping", 0.5));
  REQUIRE(damped->factorize(J) == FactorStatus::Ok);
  CHECK_FALSE(damped->exact());
  const MatrixXd D(J);
  const VectorXd r = random_vector(3, 1);
  VectorXd dx(5);
  damped->solve(r, dx);
  const VectorXd expected = D.transpose() * (D * D.transpose() + 0.25 * MatrixXd::Identity(3, 3)).ldlt().solve(r);
  CHECK(relative_error(dx, expected) < 1e-12);
}

TEST_CASE("cholmod refuses an ill-conditioned J rather than lose its digits", "[sparse][backend]") {
  SparseMatrix<double> J(3, 4);
  J.insert(0, 0) = 1.0;
  J.insert(1, 1) = 1.0;
  J.insert(2, 2) = 1e-7;
  J.insert(2, 3) = 1e-7;
  J.makeCompressed();
  const auto cholmod = plugins().backends.create("cholmod", {});
  CHECK(cholmod->factorize(J) == FactorStatus::Singular);
  CHECK_THAT(cholmod->message(), Catch::Contains("ill-conditioned") && Catch::Contains("use spqr"));
  const auto relaxed = plugins().backends.create("cholmod", Config().set("max_condition", 1e9));
  CHECK(relaxed->factorize(J) == FactorStatus::Ok);
}
#endif
