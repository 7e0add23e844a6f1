// `petsc` by name, with its declared settings.
#include "tvsolve/backends/petsc.hpp"

namespace tvsolve {

void register_petsc_backends(BackendRegistry& registry) {
  const PetscOptions defaults;
  registry.add(
      "petsc",
      "PETSc KSP on J J^T y = r, dx = J^T y, on a (MPI)AIJ J: CG with AMG (gamg, hypre) kept "
      "across samples, or a direct Cholesky (mumps, cholmod); runs distributed under mpirun",
      Schema()
          .choice("solver", "cg", {"cg", "direct"},
                  "cg: conjugate gradients with `preconditioner`; direct: a Cholesky "
                  "factorization of J J^T (`factorization`) refreshed at every sample")
          .choice("preconditioner", defaults.preconditioner, {"gamg", "hypre", "jacobi", "none"},
                  "cg: gamg (PETSc's AMG), hypre (BoomerAMG), jacobi, none")
          .choice("factorization", defaults.factorization, {"mumps", "cholmod", "petsc"},
                  "direct: mumps (any number of ranks), cholmod or petsc (one process)")
          .real("tolerance", defaults.tolerance, "cg: stop when ||r - J J^T y|| <= tolerance * ||r||",
                Range::open(0.0, 1.0))
          .integer("max_iterations", defaults.max_iterations,
                   "cg: iterations per solve before it counts as not converged", Range::at_least(1))
          .real("refresh", defaults.refresh,
                "cg: rebuild the preconditioner once a solve takes more than refresh * (its "
                "iterations when built) + 2; 0: at every sample",
                Range::at_least(0.0))
          .boolean("warm_start", defaults.warm_start, "cg: start y from the previous samples' solves")
          .integer("history", defaults.history,
                   "cg with warm_start: y starts from the combination of the last `history` "
                   "solutions whose right-hand sides best fit the new one (least squares); 0: "
                   "the previous y",
                   Range::closed(0, PetscOptions::kMaxHistory))
          .text("options", "",
                "PETSc options of this backend alone, e.g. '-pc_gamg_threshold 0.02'; they "
                "win over PETSC_OPTIONS"),
      [](const Settings& s) -> std::unique_ptr<PseudoInverse> {
        PetscOptions o;
        o.solver = s.text("solver") == "direct" ? PetscSolver::Direct : PetscSolver::Cg;
        o.preconditioner = s.text("preconditioner");
        o.factorization = s.text("factorization");
        o.tolerance = s.real("tolerance");
        o.max_iterations = static_cast<int>(s.integer("max_iterations"));
        o.refresh = s.real("refresh");
        o.warm_start = s.boolean("warm_start");
        o.history = static_cast<int>(s.integer("history"));
        o.options = s.text("options");
        return make_petsc_pseudo_inverse(o);
      });
}

}  // namespace tvsolve
