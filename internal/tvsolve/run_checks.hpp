// What a run checks before its first sample that concerns its processes and its trace: under
// mpirun every rank runs rank 0's description and any rank's refusal stops every rank (none is
// left waiting in a collective); what a distributed run cannot write.
#pragma once

#include "tvsolve/distribution.hpp"
#include "tvsolve/experiment.hpp"

#include <exception>
#include <stdexcept>

namespace tvsolve {

// Ends a rank that stops because another said why: exit code 2, nothing printed.
struct StoppedByAnotherRank {};

// An error whose line names its ranks already.
struct RanksError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The ranks' refusals before the run (`refused`: this rank's, or none), agreed on by every
// rank: where any refused, the lowest refusing rank throws its error (naming its rank when it
// is not 0) and every other throws StoppedByAnotherRank. In one process: rethrows `refused`.
void stop_if_any_refused(const ProcessGroup& processes, const std::exception_ptr& refused);

// Every rank must run rank 0's description (an MPMD launch may give each its own flags): a
// mixed run would be silently wrong, or deadlock in the first collective sized by n. Compared
// before anything is built; `mine` is null where this rank's did not parse.
void agree_on_description(const ProcessGroup& processes, const RunSpec* mine,
                          std::exception_ptr refused);

// What a run spread over several processes cannot write (docs/distributed.md): the state in
// the trace, checkpoints. Throws std::invalid_argument naming the setting.
void check_distributed_outputs(const Problem& problem, const ProcessGroup& processes,
                               const RunOutputs& outputs, bool checkpoints);

}  // namespace tvsolve
