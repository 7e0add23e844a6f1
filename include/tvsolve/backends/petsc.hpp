// The optional PETSc layer (tvsolve::petsc, backends/petsc; docs/distributed.md):
// the `petsc` backend — dx = Jᵀ y with (J Jᵀ) y = r solved by PETSc's KSP on a
// MATMPIAIJ J, by CG with algebraic multigrid (GAMG, hypre BoomerAMG) or by a
// direct factorization (MUMPS, CHOLMOD) — and grid-linear and bratu spread
// over the ranks of an MPI run, each rank holding only its block.
//
// PETSc is started on first use (PetscInitialize, which starts MPI) and
// finalized at exit. Each backend reads PETSc options from a database of its
// own: the PETSC_OPTIONS environment variable's, with its `options` setting over
// them; one backend's options never reach another (docs/distributed.md).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/problems/sparse.hpp"

#include <memory>
#include <string>

namespace tvsolve {

enum class PetscSolver { Cg, Direct };

struct PetscOptions {
  PetscSolver solver = PetscSolver::Cg;
  std::string preconditioner = "gamg";  // cg: gamg, hypre (BoomerAMG), jacobi, none
  std::string factorization = "mumps";  // direct: mumps, cholmod (one process), petsc
  double tolerance = 1e-10;             // cg: ‖r − J Jᵀ y‖ ≤ tolerance · ‖r‖
  int max_iterations = 10000;
  // cg: the preconditioner built at one sample is kept for the next ones until a
  // solve takes more than refresh · (its iterations when built) + 2; then it is
  // rebuilt at the next sample. 0: rebuilt at every sample.
  double refresh = 2.0;
  bool warm_start = true;  // cg: y starts from the previous samples' solves
  // cg with warm_start: y starts from Σ α_i y_i of the last `history` solves, the α
  // fitting the new r by their r_i in least squares (Fischer's projection); 0: from
  // the previous y as it is.
  int history = 4;
  static constexpr int kMaxHistory = 64;
  std::string options;     // PETSc options of this backend alone ("-pc_gamg_threshold 0.02")
  bool IsValid(std::string* why) const;
};

// Throws std::invalid_argument on invalid options.
std::unique_ptr<PseudoInverse> make_petsc_pseudo_inverse(const PetscOptions& options);

// grid-linear over the ranks of PETSC_COMM_WORLD: a block of grid nodes per
// rank, with their equations and (node-major, GridLinearSystem::to_node_major)
// their unknowns. On one rank it is the whole problem, its unknowns renumbered.
std::unique_ptr<Problem> make_distributed_grid_linear(const GridLinearOptions& options);
// bratu over the ranks: an even block of the grid's points per rank, as equations and unknowns.
std::unique_ptr<Problem> make_distributed_bratu(const BratuOptions& options);

// The processes of an MPI run: PETSc is started when an MPI launcher started this
// process (mpirun, srun), and {0, 1} is returned, starting nothing, otherwise.
bool launched_by_mpi();
ProcessGroup mpi_processes();
// MPI_Abort of PETSC_COMM_WORLD with `code`, when PETSc was started; returns otherwise.
void abort_mpi_processes(int code);

void register_petsc_backends(BackendRegistry& registry);

}  // namespace tvsolve
