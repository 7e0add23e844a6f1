// A batch over the processes of an MPI run (mpirun, srun): each rank runs its round-robin
// share of the runs on its own threads, and rank 0 gathers them by index. The results are
// those of one process, bit for bit, since a run depends on its index alone.
#pragma once

#include "tvsolve/distribution.hpp"
#include "tvsolve/experiments/batch.hpp"

#include <exception>

namespace tvsolve {

// Every rank must run rank 0's batch and slice (an MPMD launch may give each its own flags),
// compared by batch_description_text before any run; `mine` is null where this rank's did
// not parse (`refused` says why). Any rank's refusal stops every rank: the lowest refusing
// rank throws its error, the others StoppedByAnotherRank (run_checks.hpp).
void agree_on_batch(const ProcessGroup& processes, const BatchSpec* mine,
                    std::exception_ptr refused);

// spec.slice's runs, spread over the processes (in one process: run_batch). On rank 0 the
// result holds all of the slice's runs, by index, with the status, MSSRE and ACTPU of each
// (the rest of a run's Summary stays on its rank); on the others, their own. A refusal or a
// failure on any rank stops every rank before the results are gathered, as above.
BatchResult run_batch_on_ranks(const Plugins& plugins, const BatchSpec& spec,
                               const ProcessGroup& processes);

}  // namespace tvsolve
