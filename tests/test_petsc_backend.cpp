// The petsc backend in one process: each of its solvers gives cholmod's J⁺u
// and cholmod's trace, the preconditioner kept across samples still converges,
// and grid-linear's node-major numbering (what a distributed rank uses) is a
// permutation of the unknowns that leaves the run unchanged. The runs across
// MPI ranks are tests/mpi (ctest runs them under mpirun -n 2).
#include "petsc_runs.hpp"

#include "tvsolve/backends/petsc.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>

using namespace tvsolve;
using namespace tvsolve_petsc_test;

TEST_CASE("petsc: every solver gives cholmod's trace on grid-linear", "[petsc][sparse]") {
  for (GridKind kind : {GridKind::Well, GridKind::Laplacian}) {
    const GridLinearSystem problem(grid(kind, 900));
    const Result reference = run(problem, "cholmod", Config());
    REQUIRE(reference.summary.status == RunStatus::Completed);
    const std::vector<Config> settings{
        Config().set("preconditioner", "gamg").set("tolerance", 1e-13),
        Config().set("preconditioner", "hypre").set("tolerance", 1e-13),
        Config().set("preconditioner", "jacobi").set("tolerance", 1e-13),
        Config().set("solver", "direct").set("factorization", "mumps"),
        Config().set("solver", "direct").set("factorization", "cholmod"),
        Config().set("solver", "direct").set("factorization", "petsc")};
    for (const Config& s : settings) {
      const Result r = run(problem, "petsc", s);
      INFO(problem.name() << ", petsc " << s.get_string("solver", "cg") << " "
                          << s.get_string("preconditioner", "") << s.get_string("factorization", ""));
      REQUIRE(r.summary.status == RunStatus::Completed);
      CHECK(largest_relative_difference(r, reference) < 1e-8);
    }
  }
}

TEST_CASE("petsc: a kept AMG preconditioner and a warm start still converge, in fewer iterations",
          "[petsc][sparse]") {
  const GridLinearSystem problem(grid(GridKind::Laplacian, 5000));
  const Config kept = Config().set("preconditioner", "gamg").set("tolerance", 1e-10);
  const auto total = [](const Result& r) { return r.summary.solver_iterations; };
  // A smooth right-hand side from sample to sample (constant noise): y_k is near y_{k-1}.
  const Result warm = run(problem, "petsc", kept, "mni", "constant:1");
  const Result cold = run(problem, "petsc", Config(kept).set("warm_start", "false"), "mni", "constant:1");
  const Result rebuilt =
      run(problem, "petsc", Config(kept).set("refresh", 0.0), "mni", "constant:1");
  REQUIRE(warm.summary.status == RunStatus::Completed);
  REQUIRE(cold.summary.status == RunStatus::Completed);
  CHECK(total(warm) < total(cold));
  CHECK(largest_relative_difference(warm, cold) < 1e-7);
  // Kept, the preconditioner serves as well as one rebuilt at every sample (the same
  // operator's hierarchy, a sample old), and the refresh rule bounds the climb.
  CHECK(largest_relative_difference(warm, rebuilt) < 1e-7);
  CHECK(warm.summary.max_solver_iterations <= 2 * warm.trace[0].iterations + 3);
}

TEST_CASE("petsc: the history of solves starts CG nearer than the previous y does",
          "[petsc][sparse]") {
  // Constant noise: r_k changes smoothly from sample to sample, and a combination of
  // the last few r_i fits it far better than r_{k-1} alone.
  const GridLinearSystem problem(grid(GridKind::Laplacian, 5000));
  const Config hypre = Config().set("preconditioner", "hypre").set("tolerance", 1e-10);
  const Result projected = run(problem, "petsc", hypre, "mni", "constant:1");
  const Result previous = run(problem, "petsc", Config(hypre).set("history", 0), "mni", "constant:1");
  REQUIRE(projected.summary.status == RunStatus::Completed);
  REQUIRE(previous.summary.status == RunStatus::Completed);
  INFO(projected.summary.solver_iterations << " iterations against "
                                           << previous.summary.solver_iterations);
  CHECK(projected.summary.solver_iterations < 0.75 * previous.summary.solver_iterations);
  CHECK(largest_relative_difference(projected, previous) < 1e-7);
  // history = 1 is the previous y scaled to fit r: no worse than taking it as it is.
  const Result one = run(problem, "petsc", Config(hypre).set("history", 1), "mni", "constant:1");
  CHECK(one.summary.solver_iterations <= previous.summary.solver_iterations);
}

TEST_CASE("petsc: grid-linear's node-major numbering permutes the unknowns", "[petsc][sparse]") {
  for (GridKind kind : {GridKind::Well, GridKind::Laplacian}) {
    for (int dim : {2, 3}) {
      GridLinearOptions o = grid(kind, dim == 2 ? 400 : 729);
      o.dim = dim;
      const GridLinearSystem p(o);
      std::set<long> seen;
      for (long j = 0; j < p.cols(); ++j) {
        const long u = p.to_node_major(j);
        REQUIRE(u >= 0);
        REQUIRE(u < p.cols());
        REQUIRE(p.from_node_major(u) == j);
        seen.insert(u);
      }
      REQUIRE(static_cast<long>(seen.size()) == p.cols());
      REQUIRE(p.node_major_first(p.nodes()) == p.cols());
      // row_columns(i) is row i of the pattern.
      const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = p.jacobian_pattern();
      std::vector<long> columns;
      for (long i = 0; i < p.rows(); ++i) {
        p.row_columns(i, columns);
        std::sort(columns.begin(), columns.end());
        std::vector<long> expected;
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it)
          expected.push_back(it.col());
        REQUIRE(columns == expected);
      }
    }
  }
}

TEST_CASE("petsc: the distributed grid-linear on one rank is the whole problem renumbered",
          "[petsc][sparse]") {
  for (GridKind kind : {GridKind::Well, GridKind::Laplacian}) {
    const GridLinearSystem whole(grid(kind, 900));
    const auto spread = make_distributed_grid_linear(grid(kind, 900));
    REQUIRE(spread->distribution() != nullptr);
    REQUIRE(spread->distribution()->ranks() == 1);
    REQUIRE(spread->rows() == whole.rows());
    REQUIRE(spread->cols() == whole.cols());
    const Config direct = Config().set("solver", "direct");
    CHECK(largest_relative_difference(run(*spread, "petsc", direct),
                                      run(whole, "cholmod", Config())) < 1e-8);
    // ZNN reads f_t: the distributed f_t is the whole one's too.
    CHECK(largest_relative_difference(run(*spread, "petsc", direct, "znn"),
                                      run(whole, "cholmod", Config(), "znn")) < 1e-8);
  }
}

TEST_CASE("petsc: a program run by a one-process MPI run is not taken for an MPI rank", "[petsc]") {
  // What the launchers set, and what an MPI singleton leaves in the environment of the
  // programs it runs (PMIX_RANK and OMPI_MCA_ess=singleton, Open MPI 4.1).
  const char* names[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "OMPI_MCA_ess"};
  std::vector<std::pair<std::string, std::string>> saved;
  for (const char* name : names)
    if (const char* v = std::getenv(name)) saved.emplace_back(name, v);
  const auto only = [&](std::initializer_list<std::pair<const char*, const char*>> set) {
    for (const char* name : names) ::unsetenv(name);
    for (const auto& [name, value] : set) ::setenv(name, value, 1);
    return launched_by_mpi();
  };
  CHECK_FALSE(only({}));
  CHECK(only({{"OMPI_COMM_WORLD_SIZE", "2"}}));
  CHECK(only({{"PMI_SIZE", "2"}}));
  CHECK(only({{"PMIX_RANK", "1"}}));                                   // srun --mpi=pmix
  CHECK_FALSE(only({{"PMIX_RANK", "0"}, {"OMPI_MCA_ess", "singleton"}}));  // a singleton's child
  CHECK(only({{"OMPI_COMM_WORLD_SIZE", "2"}, {"PMIX_RANK", "0"}, {"OMPI_MCA_ess", "singleton"}}));
  for (const char* name : names) ::unsetenv(name);
  for (const auto& [name, value] : saved) ::setenv(name.c_str(), value.c_str(), 1);
}

TEST_CASE("petsc: bad settings are refused with the reason", "[petsc]") {
  REQUIRE_THROWS_WITH(plugins().backend("petsc", Config().set("preconditioner", "ilu"))(),
                      Catch::Contains("preconditioner"));
  PetscOptions o;
  o.refresh = -1.0;
  REQUIRE_THROWS_WITH(make_petsc_pseudo_inverse(o), Catch::Contains("refresh"));
  o = PetscOptions();
  for (int history : {-1, PetscOptions::kMaxHistory + 1}) {
    o.history = history;
    REQUIRE_THROWS_WITH(make_petsc_pseudo_inverse(o), Catch::Contains("history"));
  }
  REQUIRE_THROWS_WITH(plugins().backend("petsc", Config().set("history", 65))(),
                      Catch::Contains("history"));
  // A dense problem is refused before the first sample.
  const auto dense = plugins().problem("paper-linear", Config());
  REQUIRE_THROWS_WITH(plugins().stepper("nri", {}, "petsc", Config())
                          ->reset(*dense, Eigen::VectorXd::Zero(dense->cols())),
                      Catch::Contains("sparse"));
}
