// SIGINT and SIGTERM in a program that writes output files (the `tvsolve` tool). Where the
// work polls the interrupt flag (a run, a batch: SimulateOptions::interrupt, BatchSpec::interrupt),
// the first signal raises it: the run stops before its next sample and writes what it computed
// (`tvsolve run` its trace, summary and checkpoint, exit code 130). The second signal — or the
// first, where nothing polls the flag — removes the temporaries of unfinished output files
// (OutputFile, remove_temporaries_now) and ends the process by the signal's default action, so
// that no temporary is ever left behind.
#pragma once

#include <atomic>

namespace tvsolve::report {

// Installs the handlers (process-wide); `graceful`: the work polls interrupt_flag().
void handle_signals(bool graceful);
// Raised by the first signal of a graceful command; the library raises it too to stop a run
// of its own accord (a checkpoint that cannot be written, report/run_job.hpp).
std::atomic<bool>& interrupt_flag();
// The interrupt came from this process's parent: under mpirun, the launcher aborting the job
// (signalled, it sends SIGTERM to every rank and SIGKILL a second later, and no longer answers
// the rank's MPI_Finalize, which then waits for it until the SIGKILL).
bool interrupted_by_parent();

}  // namespace tvsolve::report
