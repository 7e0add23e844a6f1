// Whose PETSc options a petsc backend reads: its own (backends/petsc/own_options.hpp).
// One backend's `options` reach neither another backend in the process nor, from the
// instance Plugins::backend builds to check the settings, the backends made after
// it; and PETSC_OPTIONS from the environment still reaches every backend, between
// the backend's settings and its `options` (ctest runs that case with PETSC_OPTIONS
// set: tests/CMakeLists.txt).
#include "petsc_runs.hpp"

#include <cstdlib>
#include <string>

using namespace tvsolve;
using namespace tvsolve_petsc_test;

namespace {

const Config jacobi = Config().set("preconditioner", "jacobi");

}  // namespace

TEST_CASE("petsc: a backend's options reach no other backend", "[petsc]") {
  const GridLinearSystem problem(grid(GridKind::Laplacian, 900));
  // Plugins::backend builds one backend with these settings now, to check them.
  const BackendMaker capped =
      plugins().backend("petsc", Config(jacobi).set("options", "-ksp_max_it 1"));
  auto plain = plugins().backend("petsc", jacobi)();
  auto one = capped();
  for (int round = 0; round < 2; ++round) {  // in turns: neither changes the other
    const SolveReport mine = solve_once(*one, problem);
    CHECK_FALSE(mine.converged);
    CHECK(mine.iterations == 1);
    CHECK_THAT(one->message(), Catch::Contains("DIVERGED_ITS"));
    const SolveReport other = solve_once(*plain, problem);
    CHECK(other.converged);
    CHECK(other.iterations > 1);
  }
  // Options PETSc reads in objects it makes inside the backend's (gamg's level
  // smoothers) come from the backend's own options too, and from no one else's.
  auto odd = plugins().backend("petsc", Config().set("options", "-mg_levels_ksp_type nonesuch"))();
  CHECK_THROWS_WITH(solve_once(*odd, problem), Catch::Contains("KSPSolve"));
  auto gamg = plugins().backend("petsc", Config())();
  const SolveReport amg = solve_once(*gamg, problem);
  CHECK(amg.converged);
  CHECK(amg.iterations > 0);
}

// Run by the ctest test "petsc: PETSC_OPTIONS reaches each backend", which sets
// PETSC_OPTIONS; hidden from the ordinary run.
TEST_CASE("petsc: PETSC_OPTIONS reaches each backend, under its options setting",
          "[.][petsc-env]") {
  const char* env = std::getenv("PETSC_OPTIONS");
  REQUIRE(env != nullptr);
  REQUIRE(std::string(env) ==
          "-options_left -ksp_max_it 1 -pc_hypre_boomeramg_coarsen_type nonesuch");
  const GridLinearSystem problem(grid(GridKind::Laplacian, 900));
  // Over the backend's settings: max_iterations (10000) gives way to -ksp_max_it 1.
  auto plain = plugins().backend("petsc", jacobi)();
  const SolveReport capped = solve_once(*plain, problem);
  CHECK_FALSE(capped.converged);
  CHECK(capped.iterations == 1);
  CHECK_THAT(plain->message(), Catch::Contains("DIVERGED_ITS"));
  // Under the options setting.
  auto uncapped = plugins().backend("petsc", Config(jacobi).set("options", "-ksp_max_it 10000"))();
  const SolveReport full = solve_once(*uncapped, problem);
  CHECK(full.converged);
  CHECK(full.iterations > 1);
  // Over the backend's BoomerAMG defaults: the user's coarsening (here one hypre refuses)
  // is the one tried, not HMIS: refused when the backend is made (bad input, not a status).
  const Config hypre = Config().set("preconditioner", "hypre");
  CHECK_THROWS_WITH(plugins().backend("petsc", Config(hypre).set("options", "-ksp_max_it 10000")),
                    Catch::Contains("nonesuch") || Catch::Contains("KSPSetFromOptions"));
  auto hmis = plugins().backend(
      "petsc", Config(hypre).set("options",
                                 "-ksp_max_it 10000 -pc_hypre_boomeramg_coarsen_type HMIS"))();
  CHECK(solve_once(*hmis, problem).converged);
}
