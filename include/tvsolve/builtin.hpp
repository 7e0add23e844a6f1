// The built-in plugin set: the core's rules and disturbance models, the dense
// backends, the linear problems and the robots. Made once, on first use, and
// read-only afterwards; copy it to add plugins of your own (plugins.hpp).
#pragma once

#include "tvsolve/distribution.hpp"
#include "tvsolve/plugins.hpp"

#include <string>
#include <vector>

namespace tvsolve {

const Plugins& builtin_plugins();
// The set a program runs with: a copy of the built-in set, with the plugin files of
// TVSOLVE_PLUGIN_PATH loaded into it and then `files` (plugin_loader.hpp; std::invalid_argument
// naming the file that is refused).
Plugins program_plugins(const std::vector<std::string>& files);

// This process's place in an MPI run (mpirun, srun) when the PETSc layer is
// built in and an MPI launcher started it; {0, 1} otherwise (docs/distributed.md).
ProcessGroup run_processes();
// Ends every process of that run with `code` (MPI_Abort): what a rank that fails alone
// does, so that no other waits for it forever. Without MPI it returns.
void abort_run_processes(int code);
// True in a rank past 0 of an MPI launch whose ranks all run one command line (Open MPI's
// mpirun with one program: no `:`), known from the launcher's environment alone, before MPI
// starts: a refusal of that line is rank 0's too, and rank 0 alone prints it. False in one
// process, in an MPMD launch and under a launcher that does not say, where each rank prints
// its own.
bool error_printed_by_rank_zero();

}  // namespace tvsolve
