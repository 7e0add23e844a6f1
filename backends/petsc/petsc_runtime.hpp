// PETSc (and MPI) for this layer: started once per process, errors as exceptions,
// and the ranks of PETSC_COMM_WORLD as the core's Distribution.
#pragma once

#include "tvsolve/distribution.hpp"

#include <petscsys.h>

#include <string>

namespace tvsolve::petsc {

// Initializes PETSc (MPI with it) the first time; finalized when the process exits.
// PETSc's own signal handlers stay off: the CLI handles SIGINT itself.
void ensure_initialized();

// This process's rank and the number of ranks of PETSC_COMM_WORLD (starting PETSc).
ProcessGroup world();

// Throws std::runtime_error with PETSc's message, in one line, when `code` is an error;
// tvsolve::OutOfMemory when PETSc could not allocate (PETSC_ERR_MEM); as check_options for a
// type name PETSc does not know (PETSC_ERR_ARG_UNKNOWN_TYPE), which only options give.
void check(PetscErrorCode code, const char* what);
// The same for a call that reads PETSc's options (KSPSetFromOptions): an error there is the
// user's options refused, std::invalid_argument (bad input: the tool's exit code 2).
void check_options(PetscErrorCode code, const char* what);

// The ranks of `comm` (PETSC_COMM_WORLD in a run, PETSC_COMM_SELF alone).
class MpiDistribution final : public Distribution {
 public:
  MpiDistribution(MPI_Comm comm, BlockLayout layout);
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  const BlockLayout& layout() const override { return layout_; }
  double sum(double local) const override;
  bool all(bool local) const override;
  MPI_Comm comm() const { return comm_; }

 private:
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  BlockLayout layout_;
};

// [first, first + count) of `total` items split evenly over `ranks`, as PETSc splits them.
struct Split {
  long first = 0, count = 0;
};
Split even_split(long total, int rank, int ranks);

}  // namespace tvsolve::petsc
