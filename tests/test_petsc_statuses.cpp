// What the petsc backend's failures are called: PETSc options it refuses are bad input (exit 2,
// one line naming the option), whether they arrive through PETSC_OPTIONS or the backend's
// `options` setting and whether PETSc reads them when the backend is made or later; PETSc's own
// start refused (an options file that does not exist) is one line too, never its traceback.
// Under mpirun -n 2: tests/mpi/cli_traces.py.
#include "petsc_runs.hpp"

#include "cli_runner.hpp"

#include <algorithm>
#include <string>

using namespace tvsolve;
using namespace tvsolve_petsc_test;

TEST_CASE("petsc: options PETSc refuses are refused when the backend is made", "[petsc]") {
  CHECK_THROWS_WITH(plugins().backend("petsc", Config().set("options", "-ksp_type nonsense")),
                    Catch::Contains("Unable to find requested KSP type nonsense") &&
                        !Catch::Contains("\n"));
  CHECK_THROWS_AS(plugins().backend("petsc", Config().set("options", "-pc_type nonsense")),
                  std::invalid_argument);
  CHECK_NOTHROW(plugins().backend("petsc", Config().set("options", "-ksp_type gmres")));
}

TEST_CASE("petsc: an option PETSc reads only inside the solve is bad input there",
          "[petsc]") {
  // gamg makes its levels' smoothers when it is set up, inside KSPSolve.
  const GridLinearSystem problem(grid(GridKind::Laplacian, 900));
  auto odd = plugins().backend("petsc", Config().set("options", "-mg_levels_ksp_type nonesuch"))();
  CHECK_THROWS_WITH(solve_once(*odd, problem),
                    Catch::Contains("KSPSolve") && Catch::Contains("nonesuch"));
}

TEST_CASE("petsc: the tool refuses PETSc's options in one line with exit 2", "[petsc][cli]") {
  using tvsolve_test::run_cli;
  const std::string args = "run --problem grid-linear --set n=100 --backend petsc --tf 0.05";
  for (const auto& [env, expected] : std::initializer_list<std::pair<const char*, const char*>>{
           {"PETSC_OPTIONS='-ksp_type nonsense'", "Unable to find requested KSP type nonsense"},
           {"PETSC_OPTIONS='-pc_type nonsense'", "Unable to find requested PC type nonsense"},
           {"PETSC_OPTIONS='-options_file /nonexistent/petsc-options'",
            "Unable to open options file"}}) {
    INFO(env);
    const auto out = run_cli(args, env);
    CHECK(out.code == 2);
    CHECK_THAT(out.text, Catch::StartsWith("tvsolve: error: ") && Catch::Contains(expected) &&
                             Catch::EndsWith("\n"));
    CHECK(std::count(out.text.begin(), out.text.end(), '\n') == 1);  // not PETSc's 16 lines
  }
  const auto setting = run_cli(args + " --backend.options '-ksp_type nonsense'");
  CHECK(setting.code == 2);
  CHECK(std::count(setting.text.begin(), setting.text.end(), '\n') == 1);
}
