// One run with everything it writes — its CSV trace, JSON summary, figure and checkpoints —
// fresh or resumed from a checkpoint: the work of `tvsolve run` once its flags are parsed, so
// that any front end (the CLI, Python) runs a described run the same way.
//
// Two steps, so that a front end can do something between them (`run --dump` writes the TOML
// file of the run once its pieces are known to build, and does not run): PreparedRun's
// constructor makes the pieces and checks what needs no output written; run() checks the
// outputs together (OutputPlan), runs, and writes. Under mpirun every rank runs the job, rank 0
// alone prints and writes, and every check's refusal is agreed on by every rank before anyone
// goes on (run_checks.hpp), so that none is left waiting in a collective call.
#pragma once

#include "tvsolve/checkpoint.hpp"
#include "tvsolve/distribution.hpp"
#include "tvsolve/experiment.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/run_spec.hpp"

#include <atomic>
#include <functional>
#include <ostream>
#include <string>

namespace tvsolve::report {

// Checkpoint every this many samples when a checkpoint file is given without a cadence.
constexpr long kDefaultCheckpointEvery = 10000;

struct RunJob {
  Experiment experiment;  // the description and its outputs (trace, JSON, figure)
  std::string input;      // the experiment file it was read from ("" none): no output replaces it
  std::string resume;     // the checkpoint file it resumes from ("" a fresh run)
  Checkpoint saved;       // resuming: that checkpoint (read_checkpoint_file)
  std::string checkpoint;  // where its checkpoints go ("" none)
  long checkpoint_every = kDefaultCheckpointEvery;
  // Raised (by a signal handler, say): the run stops before its next sample, writes what it has
  // and a checkpoint. The job raises it too when a checkpoint cannot be written.
  std::atomic<bool>* interrupt = nullptr;
  ProcessGroup processes;  // this process's place in an MPI run ({0, 1}: alone)
  // Ends every process with a code (abort_run_processes): how a rank that fails alone mid-run
  // stops the others. Unset: the error is thrown on this rank only.
  std::function<void(int)> abort_processes;
  // How the surface that made the job spells a field or option in its messages: the library
  // names settings ("json", "resume"); the CLI spells its flags ("--json").
  std::function<std::string(const std::string& key)> spelled = [](const std::string& key) {
    return key;
  };
  // The command that continues an interrupted run from `checkpoint`, for the line that says
  // where it went ("" none).
  std::function<std::string(const std::string& checkpoint)> continue_command;
};

// The ranks past 0 print nothing: their stdout goes nowhere (errors still reach stderr).
void silence_standard_output();
// A rank whose run the launcher stopped (mpirun aborting the job: SIGTERM to every rank, SIGKILL
// a second later) leaves now with the run's exit code, files written and streams flushed, rather
// than be killed in an MPI_Finalize the launcher no longer answers (docs/distributed.md).
void leave_if_stopped_by_launcher(RunStatus status, const ProcessGroup& processes);

// The checkpoint file `path`, read and checked; throws std::invalid_argument naming it.
Checkpoint read_checkpoint_file(const std::string& path);

// Makes `job` a resumption of job.saved: its description is the checkpoint's (the outputs stay
// the job's), checkpoints go on into the file resumed unless job.checkpoint names another, at
// the checkpoint's cadence unless `every_given`.
void resume_job(RunJob& job, bool every_given);

class PreparedRun {
 public:
  // The job's outputs planned, its pieces made (collective for a distributed problem), and what
  // a distributed run cannot write refused — on every rank, any rank's refusal stopping all.
  // Throws std::invalid_argument (or StoppedByAnotherRank) with one line.
  PreparedRun(const Plugins& plugins, RunJob job);

  const RunJob& job() const { return job_; }
  const RunParts& parts() const { return parts_; }

  // Checks every output together (paths, gnuplot for a figure, the trace's size) before the
  // first sample, runs, and writes the outputs; rank 0 prints to `out` what it wrote. Returns
  // the run's Result (a run that stopped early is a result: its status says why). Throws
  // report::OutputError when a checkpoint could not be written (after printing the summary).
  Result run(const Plugins& plugins, std::ostream& out);

 private:
  RunJob job_;
  RunParts parts_;
};

}  // namespace tvsolve::report
