#include "tvsolve/run_checks.hpp"

#include "tvsolve/checkpoint.hpp"

#include <string>

namespace tvsolve {

void stop_if_any_refused(const ProcessGroup& processes, const std::exception_ptr& refused) {
  if (processes.size <= 1) {
    if (refused) std::rethrow_exception(refused);
    return;
  }
  const long first = processes.minimum(refused ? processes.rank : processes.size);
  if (first == processes.size) return;
  if (first != processes.rank) throw StoppedByAnotherRank{};
  if (processes.rank == 0) std::rethrow_exception(refused);
  try {
    std::rethrow_exception(refused);
  } catch (const RanksError&) {
    throw;
  } catch (const std::exception& error) {
    throw RanksError(std::string(error.what()) + " (on rank " + std::to_string(processes.rank) +
                     ")");
  }
}

void agree_on_description(const ProcessGroup& processes, const RunSpec* mine,
                          std::exception_ptr refused) {
  if (processes.size > 1) {
    const std::string first =
        processes.broadcast(processes.rank == 0 && mine ? description_text(*mine) : "");
    if (processes.rank != 0 && mine && !first.empty() && first != description_text(*mine)) {
      try {
        refused = std::make_exception_ptr(RanksError(
            "the MPI ranks run different descriptions: rank " + std::to_string(processes.rank) +
            "'s differs from rank 0's (" +
            description_difference(*mine, parse_description(first)) + ")"));
      } catch (...) {
        refused = std::current_exception();
      }
    }
  }
  stop_if_any_refused(processes, refused);  // rank 0's own error, if it had one, comes first
}

void check_distributed_outputs(const Problem& problem, const ProcessGroup& processes,
                               const RunOutputs& outputs, bool checkpoints) {
  const std::string ranks = std::to_string(processes.size) + " MPI ranks";
  if (problem.distribution() == nullptr)
    throw std::invalid_argument("problem '" + problem.name() + "' runs in one process and is " +
                                "not spread over the " + ranks +
                                " (run it without mpirun; docs/distributed.md names the "
                                "problems that are)");
  if (outputs.trace_state)
    throw std::invalid_argument("trace-state: each of the " + ranks +
                                " holds only its block of x");
  if (checkpoints)
    throw std::invalid_argument("checkpoints: each of the " + ranks +
                                " holds only its block of the state");
}

}  // namespace tvsolve
