// Runs across MPI ranks (ctest runs this program under mpirun -n 2): grid-linear
// spread over the ranks gives the trace of the whole problem on one rank and
// cholmod's trace (relative 1e-8, the tolerance of the done-when of issue 13;
// the residuals sit at the noise's level, far above rounding), each rank holds
// only its block, and the 2-rank J⁺u — through the reused MatTranspose and
// MatMatMult — is the whole problem's, sample after sample; and one backend's
// PETSc options stay its own on the ranks too.
//
// Every rank runs every test case in the same order: the collective calls match.
#include "../petsc_runs.hpp"

#include "tvsolve/backends/petsc.hpp"
#include "tvsolve/process_gather.hpp"
#include "tvsolve/backends/suitesparse.hpp"

#include <algorithm>
#include <cmath>

using namespace tvsolve;
using namespace tvsolve_petsc_test;

namespace {

int ranks() { return mpi_processes().size; }

}  // namespace

TEST_CASE("mpi: the ranks' trace is the one-rank trace and cholmod's", "[mpi][petsc]") {
  REQUIRE(ranks() >= 2);
  for (GridKind kind : {GridKind::Laplacian, GridKind::Well}) {
    const GridLinearOptions o = grid(kind, 2500);
    const auto spread = make_distributed_grid_linear(o);
    REQUIRE(spread->distribution()->ranks() == ranks());
    const GridLinearSystem whole(o);
    const Config amg = Config().set("preconditioner", "gamg").set("tolerance", 1e-12);
    const Config hypre = Config().set("preconditioner", "hypre").set("tolerance", 1e-12);
    const Config mumps = Config().set("solver", "direct");
    const Result on_ranks = run(*spread, "petsc", amg);
    const Result on_ranks_hypre = run(*spread, "petsc", hypre);
    const Result on_ranks_mumps = run(*spread, "petsc", mumps);
    const Result one_rank = run(whole, "petsc", amg);  // this rank alone (PETSC_COMM_SELF)
    const Result reference = run(whole, "cholmod", Config());
    INFO(whole.name());
    REQUIRE(on_ranks.summary.status == RunStatus::Completed);
    CHECK(largest_relative_difference(on_ranks, one_rank) < 1e-8);
    CHECK(largest_relative_difference(on_ranks, reference) < 1e-8);
    CHECK(largest_relative_difference(on_ranks_hypre, reference) < 1e-8);
    CHECK(largest_relative_difference(on_ranks_mumps, reference) < 1e-8);
    // The iterations are the ranks' common count, as the trace reports them.
    CHECK(on_ranks.summary.solver_iterations > 0);
  }
}

TEST_CASE("mpi: a rank holds only its block of x, f and J", "[mpi][petsc]") {
  const GridLinearOptions o = grid(GridKind::Laplacian, 40000);
  const GridLinearSystem sizes(o);  // for the global sizes only
  const auto spread = make_distributed_grid_linear(o);
  const Distribution& d = *spread->distribution();
  const BlockLayout& layout = d.layout();
  const double p = ranks();
  REQUIRE(layout.global_rows == sizes.rows());
  REQUIRE(layout.global_cols == sizes.cols());
  // The blocks cover the system once.
  CHECK(d.sum(spread->rows()) == sizes.rows());
  CHECK(d.sum(spread->cols()) == sizes.cols());
  CHECK(spread->rows() <= std::ceil(sizes.rows() / p));
  CHECK(spread->cols() <= std::ceil(sizes.cols() / p) + 2 * sizes.side());
  // The ghosts are one grid layer, not a share of the whole.
  CHECK(layout.ghost_cols.size() <= static_cast<std::size_t>(2 * sizes.side()));
  Evaluation eval;
  prepare_evaluation(*spread, eval);
  CHECK(eval.f.size() == spread->rows());
  CHECK(eval.J_f_x_sparse.rows() == spread->rows());
  CHECK(eval.J_f_x_sparse.cols() ==
        spread->cols() + static_cast<Eigen::Index>(layout.ghost_cols.size()));
  CHECK(d.sum(static_cast<double>(eval.J_f_x_sparse.nonZeros())) == sizes.nonzeros());
  CHECK(eval.J_f_x_sparse.nonZeros() <= std::ceil(sizes.nonzeros() / p) + 4 * sizes.side());
  auto stepper = plugins().stepper("mni", {}, "petsc", Config());
  stepper->reset(*spread, spread->default_initial_state());
  CHECK(stepper->x().size() == spread->cols());
}

TEST_CASE("mpi: J+u on the ranks is the whole problem's, sample after sample", "[mpi][petsc]") {
  // The product J Jᵀ is formed again at each sample (MAT_REUSE_MATRIX): the
  // path on which PETSc 3.18.5's MatMatTransposeMult goes wrong on 2 ranks.
  const GridLinearOptions o = grid(GridKind::Laplacian, 3000);
  const GridLinearSystem whole(o);
  const auto spread = make_distributed_grid_linear(o);
  const BlockLayout& layout = spread->distribution()->layout();
  auto petsc = plugins().backend("petsc", Config().set("solver", "direct"))();
  petsc->set_distribution(spread->distribution());
  auto cholmod = make_cholmod_pseudo_inverse();
  Evaluation mine, all;
  prepare_evaluation(*spread, mine);
  prepare_evaluation(whole, all);
  petsc->analyze(mine.J_f_x_sparse);
  cholmod->analyze(all.J_f_x_sparse);
  const EvalRequest request{true, false};
  for (double t : {0.3, 0.7, 1.1}) {
    spread->evaluate(Eigen::VectorXd::Zero(spread->cols()), t, request, mine);
    whole.evaluate(Eigen::VectorXd::Zero(whole.cols()), t, request, all);
    REQUIRE(petsc->factorize(mine.J_f_x_sparse) == FactorStatus::Ok);
    REQUIRE(cholmod->factorize(all.J_f_x_sparse) == FactorStatus::Ok);
    Eigen::VectorXd dx_mine(spread->cols()), dx_all(whole.cols());
    REQUIRE(petsc->solve(mine.f, dx_mine).converged);
    REQUIRE(cholmod->solve(all.f, dx_all).converged);
    double worst = 0.0;
    for (Eigen::Index c = 0; c < spread->cols(); ++c) {
      const long j = whole.from_node_major(layout.first_col + c);
      worst = std::max(worst, std::abs(dx_mine[c] - dx_all[j]));
    }
    CHECK(worst <= 1e-9 * dx_all.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("mpi: bratu on the ranks gives cholmod's trace, each rank its block",
          "[mpi][petsc]") {
  BratuOptions o;
  o.n = 2500;
  const auto spread = make_distributed_bratu(o);
  const BratuProblem whole(o);
  const BlockLayout& layout = spread->distribution()->layout();
  CHECK(spread->distribution()->sum(spread->rows()) == whole.rows());
  CHECK(spread->rows() <= std::ceil(whole.rows() / static_cast<double>(ranks())));
  CHECK(layout.ghost_cols.size() <= static_cast<std::size_t>(2 * whole.side()));
  // ZNN reads f_t: the rows' time derivatives are the whole problem's too.
  for (const std::string rule : {"nri", "znn"}) {
    INFO(rule);
    const Result on_ranks =
        run(*spread, "petsc", Config().set("tolerance", 1e-12), rule);
    const Result reference = run(whole, "cholmod", Config(), rule);
    REQUIRE(on_ranks.summary.status == RunStatus::Completed);
    CHECK(largest_relative_difference(on_ranks, reference) < 1e-8);
  }
}

TEST_CASE("mpi: a backend's PETSc options reach no other backend on the ranks", "[mpi][petsc]") {
  // As tests/test_petsc_options.cpp, across the ranks: the checking instance that
  // Plugins::backend builds and each one it makes keep -ksp_max_it 1 to themselves.
  const auto spread = make_distributed_grid_linear(grid(GridKind::Laplacian, 2500));
  const Config jacobi = Config().set("preconditioner", "jacobi");
  const BackendMaker capped =
      plugins().backend("petsc", Config(jacobi).set("options", "-ksp_max_it 1"));
  auto plain = plugins().backend("petsc", jacobi)();
  auto one = capped();
  for (int round = 0; round < 2; ++round) {
    const SolveReport mine = solve_once(*one, *spread);
    CHECK_FALSE(mine.converged);
    CHECK(mine.iterations == 1);
    CHECK_THAT(one->message(), Catch::Contains("DIVERGED_ITS"));
    const SolveReport other = solve_once(*plain, *spread);
    CHECK(other.converged);
    CHECK(other.iterations > 1);
  }
}

TEST_CASE("mpi: the ranks' collectives before any problem: rank 0's text, the least value",
          "[mpi][petsc]") {
  const ProcessGroup group = mpi_processes();
  REQUIRE(group.size >= 2);
  REQUIRE(group.collectives != nullptr);
  // Each rank offers its own text; every rank gets rank 0's.
  const std::string mine = "rank " + std::to_string(group.rank) + std::string(100000, 'x');
  CHECK(group.broadcast(mine) == "rank 0" + std::string(100000, 'x'));
  CHECK(group.broadcast(group.rank == 0 ? "" : "not empty").empty());
  CHECK(group.minimum(group.rank == 0 ? 7 : 3) == 3);
  CHECK(group.minimum(10 + group.rank) == 10);
  // Rank 0 gets every rank's text, by rank (of any length, an empty one too); the others none.
  const auto text = [](int r) {
    return r == 1 ? std::string() : std::string(70000 + static_cast<std::size_t>(r),
                                                 static_cast<char>('a' + r));
  };
  const auto texts = gather(group, text(group.rank));
  if (group.rank != 0) {
    CHECK(texts.empty());
  } else {
    REQUIRE(texts.size() == static_cast<std::size_t>(group.size));
    for (int r = 0; r < group.size; ++r)
      CHECK(texts[static_cast<std::size_t>(r)] == text(r));
  }
}
