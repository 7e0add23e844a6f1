#include "tvsolve/experiments/batch_job.hpp"

#include "tvsolve/experiments/batch_ranks.hpp"
#include "tvsolve/experiments/batch_shards.hpp"
#include "tvsolve/input_file.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/interrupts.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/report/run_job.hpp"
#include "tvsolve/run_checks.hpp"

#include <stdexcept>

namespace tvsolve {

namespace {

// The job's slice, and what rank 0 writes, checked (the ranks' machines may differ: rank 0's
// path is the one that counts).
void check(BatchJob& job) {
  if (!job.shard.empty()) {
    job.spec.slice = parse_shard(job.shard);
    if (job.out.empty())
      throw std::invalid_argument("--shard needs --out FILE.csv: the shard's rows, which "
                                  "`tvsolve batch-merge` joins");
  }
  if (job.processes.rank == 0) report::OutputPlan().output("--out file", job.out).check();
}

}  // namespace

int run_batch_job(const Plugins& plugins, BatchJob job, std::exception_ptr refused,
                  std::ostream& out) {
  constexpr int kStoppedByAnother = 2;  // the exit code of bad input, which another rank named
  try {
    if (!refused) check(job);
  } catch (...) {
    refused = std::current_exception();
  }
  BatchSpec spec = job.spec;
  spec.interrupt = &report::interrupt_flag();
  report::ProgressBar bar("batch", 0, "runs",
                          job.processes.rank == 0 && report::stderr_is_terminal());
  if (bar.enabled()) spec.progress = bar.tracker();
  BatchResult result;
  try {
    agree_on_batch(job.processes, refused ? nullptr : &job.spec, refused);
    if (job.processes.rank != 0) report::silence_standard_output();
    report::handle_signals(true);  // the first SIGINT stops the batch after the runs under way
    result = run_batch_on_ranks(plugins, spec, job.processes);
  } catch (const StoppedByAnotherRank&) {
    return kStoppedByAnother;
  }
  report::handle_signals(false);  // while the rows are written, a signal removes their temporary
  bar.finish();

  const bool interrupted = report::interrupt_flag().load();
  if (job.processes.rank == 0) {
    if (!job.out.empty())
      report::write_file_atomically(
          job.out, job.shard.empty()
                       ? batch_csv(result, job.timings)
                       : batch_shard_csv(result, batch_fingerprint(job.spec), job.timings));
    out << batch_summary(result) << "\n";
    if (!job.out.empty()) out << "  one row per run written to " << job.out << "\n";
  }
  // Runs that diverge are results of the batch, not errors; an interrupt is.
  const RunStatus status = interrupted ? RunStatus::Interrupted : RunStatus::Completed;
  report::leave_if_stopped_by_launcher(status, job.processes);
  return process_exit_code(status);
}

void merge_batch_job(const std::vector<std::string>& shards, const std::string& out,
                     std::ostream& print) {
  report::OutputPlan plan;
  for (const std::string& path : shards) plan.input("shard file", path);
  plan.output("--out file", out).check();
  std::vector<ShardFile> files;
  for (const std::string& path : shards)
    files.push_back({path, read_file(path, kMaxTraceBytes, "shard file")});
  const MergedBatch merged = merge_batch_shards(files);
  report::write_file_atomically(out, merged.csv);
  print << "tvsolve batch-merge: " << merged.shards << " shard" << (merged.shards == 1 ? "" : "s")
        << ", " << merged.statistics.runs << " runs, written to " << out << "\n"
        << batch_statistics_text(merged.statistics) << "\n";
}

}  // namespace tvsolve
