// SIGINT and SIGTERM in the tool. In a command that polls the interrupt flag
// (`tvsolve run`), the first signal raises it: the run stops before its next
// sample, writes its trace, summary and checkpoint, and exits with 130. The
// second signal — or the first, in a command that does not poll the flag —
// removes the temporaries of unfinished output files and ends the process by
// the signal's default action, so that no FILE.tmp is ever left behind.
#pragma once

#include <atomic>

namespace tvsolve::cli {

// Installs the handlers; `graceful`: the command polls interrupt_flag().
void handle_signals(bool graceful);
// Raised by the first signal of a graceful command, or by raise_interrupt().
const std::atomic<bool>& interrupt_flag();
// Stops a run from inside the tool (a checkpoint that cannot be written).
void raise_interrupt();

}  // namespace tvsolve::cli
