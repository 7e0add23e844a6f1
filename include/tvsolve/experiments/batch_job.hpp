// `tvsolve batch` and `tvsolve batch-merge` once their flags are parsed: the batch run over
// the job's processes with its CSV and summary, and the merge of a batch's shard files.
#pragma once

#include "tvsolve/distribution.hpp"
#include "tvsolve/experiments/batch.hpp"

#include <exception>
#include <ostream>
#include <string>
#include <vector>

namespace tvsolve {

struct BatchJob {
  BatchSpec spec;
  std::string out;       // the CSV ("" none)
  bool timings = false;  // with an actpu column
  std::string shard;     // "K/N": the K-th of N slices, its CSV a shard file ("" all the runs)
  ProcessGroup processes;  // this process's place in an MPI run ({0, 1}: alone)
};

// Runs the job, `refused` being this rank's error in making it (if it had one). Before any
// run: rank 0 checks the output, and every rank the description (agree_on_batch: any rank's
// refusal stops all, its line thrown by the lowest, std::invalid_argument). Then the runs, over
// the ranks, SIGINT and SIGTERM stopping those still to come, a progress bar on rank 0's
// terminal; rank 0 writes the CSV atomically and prints the summary to `out` (the other
// ranks' standard output is silenced). Returns the exit code: 0, 130 when interrupted, 2 on a
// rank that another's refusal stopped.
int run_batch_job(const Plugins& plugins, BatchJob job, std::exception_ptr refused,
                  std::ostream& out);

// Reads the shard files, merges them (merge_batch_shards), writes `out` atomically and prints
// what it merged. Throws std::invalid_argument, one line, before writing anything.
void merge_batch_job(const std::vector<std::string>& shards, const std::string& out,
                     std::ostream& print);

}  // namespace tvsolve
