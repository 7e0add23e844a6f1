// How a problem's unknowns and equations are spread over processes (docs/distributed.md).
//
// A distributed problem opts in by returning a Distribution from
// Problem::distribution(): each process (rank) then owns a contiguous block
// of the global unknowns and of the global equations, its Problem::rows()
// and cols() are the LOCAL sizes of its own blocks (the whole system's are
// Distribution::global_rows() and global_cols(), or tvsolve::global_rows(problem)
// and global_cols(problem) for any problem), and x, f and f_t are its own
// parts only. The rules run unchanged on those blocks (their algebra is
// elementwise); what is global — the norms and every decision to stop — goes
// through the reductions below, so that all ranks take the same decision and
// none waits alone in a collective call. The core knows nothing of MPI: the
// reductions are this abstract seam, implemented by the optional PETSc layer
// (backends/petsc). A problem written for one process returns nullptr and is
// untouched by any of this.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tvsolve {

// This rank's blocks within the global system.
struct BlockLayout {
  Eigen::Index global_rows = 0, global_cols = 0;  // M, N of the whole system
  Eigen::Index first_row = 0, first_col = 0;      // global index of this rank's first row, column
  // The local Jacobian J_f_x_sparse has rows() rows and cols() + ghost_cols.size()
  // columns: first this rank's own unknowns, then these, by their global index
  // (the unknowns of other ranks its equations read, ascending).
  std::vector<Eigen::Index> ghost_cols;
};

class Distribution {
 public:
  virtual ~Distribution() = default;
  virtual int rank() const = 0;   // this process, 0 … ranks() − 1
  virtual int ranks() const = 0;  // how many processes share the problem
  virtual const BlockLayout& layout() const = 0;
  // The whole system's M and N; the problem's rows() and cols() are this rank's blocks.
  Eigen::Index global_rows() const { return layout().global_rows; }
  Eigen::Index global_cols() const { return layout().global_cols; }
  // Collective: every rank calls them, in the same order.
  virtual double sum(double local) const = 0;  // Σ over the ranks
  virtual bool all(bool local) const = 0;      // true where every rank's is
};

// The collective calls of a run's processes before any problem (and so any
// Distribution) exists: how the ranks agree on what they run before anything
// sized by it — building a distributed problem is already collective.
// Every rank calls them, in the same order; the PETSc layer implements them.
class ProcessCollectives {
 public:
  virtual ~ProcessCollectives() = default;
  virtual std::string broadcast(const std::string& text) const = 0;  // rank 0's text, on every rank
  virtual long minimum(long local) const = 0;                          // the least over the ranks
};

// The processes of a run: this one's rank among `size` (an MPI run's, or {0, 1}),
// and their collective calls (none in one process: the calls then answer alone).
struct ProcessGroup {
  int rank = 0, size = 1;
  const ProcessCollectives* collectives = nullptr;  // lives as long as the process
  std::string broadcast(const std::string& text) const {
    return collectives ? collectives->broadcast(text) : text;
  }
  long minimum(long local) const { return collectives ? collectives->minimum(local) : local; }
};

}  // namespace tvsolve
