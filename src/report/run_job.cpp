#include "tvsolve/report/run_job.hpp"

#include "tvsolve/printable.hpp"
#include "tvsolve/run_checks.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/interrupts.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/report/run_figure.hpp"
#include "tvsolve/report/summary_json.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <streambuf>
#include <vector>

namespace tvsolve::report {
namespace {

// The exit code of a rank stopped because another failed mid-run: an output error.
constexpr int kOutputErrorCode = 1;

// Every file the job reads and writes, declared together.
OutputPlan plan_of(const RunJob& job) {
  const RunOutputs& outputs = job.experiment.outputs;
  OutputPlan plan;
  plan.input("the experiment file", job.input);
  if (job.checkpoint != job.resume) plan.input("the checkpoint of " + job.spelled("resume"), job.resume);
  plan.output("trace file", outputs.trace, true)
      .output(job.spelled("json") + " file", outputs.json)
      .output(job.spelled("plot") + " file", outputs.plot)
      .output("checkpoint file", job.checkpoint);
  return plan;
}

}  // namespace

void silence_standard_output() {
  struct Discard final : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
  };
  static Discard* const discard = new Discard;  // never destroyed: cout may flush at exit
  std::cout.rdbuf(discard);
}

void leave_if_stopped_by_launcher(RunStatus status, const ProcessGroup& processes) {
  if (status != RunStatus::Interrupted || processes.size <= 1 || !interrupted_by_parent()) return;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(process_exit_code(status));
}

Checkpoint read_checkpoint_file(const std::string& path) {
  const std::string origin = "checkpoint '" + path + "'";
  Checkpoint saved = parse_checkpoint(read_file(path, kMaxCheckpointBytes, "checkpoint"), origin);
  try {  // its counts against its run, before the trace still to write is sized by them
    check_progress(saved.spec.options, saved.progress);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(origin + ": " + error.what());
  }
  return saved;
}

void resume_job(RunJob& job, bool every_given) {
  job.experiment.spec = job.saved.spec;
  if (job.checkpoint.empty()) job.checkpoint = job.resume;  // keeps checkpointing where it was
  if (!every_given && job.saved.every > 0) job.checkpoint_every = job.saved.every;
}

PreparedRun::PreparedRun(const Plugins& plugins, RunJob job) : job_(std::move(job)) {
  if (job_.resume.empty()) job_.saved.spec = job_.experiment.spec;
  const RunOutputs& outputs = job_.experiment.outputs;
  std::exception_ptr refused;
  try {
    if (!outputs.plot.empty()) check_figure_path(outputs.plot, job_.spelled("plot"));
    parts_ = make_run(plugins, job_.experiment.spec);  // collective for a distributed problem
    if (job_.processes.size > 1)
      check_distributed_outputs(*parts_.problem, job_.processes, outputs,
                                !job_.checkpoint.empty() || !job_.resume.empty());
  } catch (...) {
    refused = std::current_exception();
  }
  stop_if_any_refused(job_.processes, refused);
  if (!outputs.trace.empty() && outputs.trace_state)
    CsvTraceWriter::check_state_columns(parts_.problem->cols());  // a 10^6 state per row is refused
}

Result PreparedRun::run(const Plugins& plugins, std::ostream& out) {
  const RunJob& job = job_;
  const RunOutputs& outputs = job.experiment.outputs;
  const bool resuming = !job.resume.empty();
  const bool writes = job.processes.rank == 0;
  const bool plot = writes && !outputs.plot.empty();
  const long first = resuming ? job.saved.progress.next_sample : 0;
  std::unique_ptr<CsvTraceWriter> writer;
  // The checks of the outputs, which only rank 0 writes. Under mpirun every rank then
  // learns whether they passed, so that none starts the run alone when rank 0 refused it.
  std::exception_ptr refused;
  try {
    if (plot && !gnuplot_available())  // before the run, not after it
      throw std::invalid_argument(job.spelled("plot") +
                                  " needs gnuplot (Debian's gnuplot-nox), which cannot be run");
    if (writes) plan_of(job).check();
    if (writes && !outputs.trace.empty())
      writer = std::make_unique<CsvTraceWriter>(outputs.trace, outputs.trace_state);
    if (writer) check_trace_size(outputs, job.experiment.spec.options, *parts_.problem, first);
  } catch (...) {
    refused = std::current_exception();
  }
  stop_if_any_refused(job.processes, refused);

  std::unique_ptr<PathRecorder> path;
  RunProgress progress_bar;
  std::vector<Observer*> observers;
  if (writes) observers.push_back(&progress_bar);
  if (writer) observers.push_back(writer.get());
  if (plot) {
    path = PathRecorder::for_problem(*parts_.problem);
    if (path) observers.push_back(path.get());
  }
  SimulateOptions options = job.experiment.spec.options;
  options.keep_trace = plot;  // the figure draws the trace from memory; the summary needs none
  options.interrupt = job.interrupt;
  std::string checkpoint_error;
  Checkpoint saved = job.saved;
  if (!job.checkpoint.empty()) {
    saved.every = job.checkpoint_every;
    options.checkpoint_every = job.checkpoint_every;
    // A checkpoint that cannot be written stops the run (the previous one stays intact).
    options.checkpoint = [&](const RunState& state) {
      if (!checkpoint_error.empty()) return;
      saved.progress = state;
      try {
        write_file_atomically(job.checkpoint, format_checkpoint(saved), "checkpoint file");
      } catch (const std::exception& error) {
        checkpoint_error = error.what();
        if (job.interrupt) job.interrupt->store(true);
      }
    };
  }
  Result result;
  try {
    result = resuming ? resume(*parts_.problem, *parts_.stepper, *parts_.disturbance, options,
                               job.saved.progress, observers)
                      : simulate(*parts_.problem, *parts_.stepper, *parts_.disturbance, parts_.x0,
                                 options, observers);
  } catch (const std::exception& error) {
    // One rank failing alone (its trace file unwritable mid-run, say) would leave the others
    // waiting in a collective call, and MPI_Finalize with them: every rank is stopped.
    if (job.processes.size > 1 && job.abort_processes) {
      std::cerr << error_line(std::string(error.what()) + " (on rank " +
                              std::to_string(job.processes.rank) + "; stopping every rank)");
      job.abort_processes(kOutputErrorCode);
    }
    throw;
  }
  const Summary& s = result.summary;
  if (writes) out << s.brief_report() << "\n";
  // (brief_report has the solver's iterations, for iterative backends and steppers)
  if (writer)
    out << "  trace written to " << outputs.trace << " (" << writer->rows()
        << " rows from k = " << first
        << (s.status == RunStatus::Completed ? "" : ", stopped early") << ")\n";
  if (!checkpoint_error.empty()) throw OutputError(checkpoint_error + "; the run stopped");
  if (writes && s.status == RunStatus::Interrupted && !job.checkpoint.empty())
    out << "  checkpoint written to " << job.checkpoint
        << (job.continue_command ? "; continue with `" + job.continue_command(job.checkpoint) + "`"
                                 : std::string())
        << "\n";
  if (writes && !outputs.json.empty()) {
    write_file_atomically(outputs.json, summary_json(job.experiment, s, plugins),
                          job.spelled("json") + " file");
    out << "  summary written to " << outputs.json << "\n";
  }
  if (plot) {
    plot_run(outputs.plot, result, path.get());
    out << "  figure written to " << outputs.plot << "\n";
  }
  return result;
}

}  // namespace tvsolve::report
