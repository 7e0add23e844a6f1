// A batch cut into shards for a job array (Slurm's --array: `tvsolve batch --shard K/N`),
// each shard's rows in a file that names its batch, and their merge into the CSV one process
// writes, byte for byte (docs/distributed.md).
#pragma once

#include "tvsolve/experiments/batch.hpp"

#include <string>
#include <vector>

namespace tvsolve {

// "K/N" → the slice {K − 1, N}: K counts from 1 to N, as `sbatch --array=1-N` numbers its
// tasks ($SLURM_ARRAY_TASK_ID). Throws std::invalid_argument, one line naming the text.
BatchSlice parse_shard(const std::string& text);

// The canonical text of what a batch computes: the tvsolve version, its base run's
// description_text, the settings placed at each point, the grid, the runs per point — not
// its threads, slice or hooks, on which no result depends. Values are compared as written.
std::string batch_description_text(const BatchSpec& spec);
// The FNV-1a hash of batch_description_text, in 16 hex digits.
std::string batch_fingerprint(const BatchSpec& spec);

// A shard file: one comment line that names the shard and its batch,
//   # tvsolve batch shard K/N of TOTAL runs, batch FINGERPRINT
// then batch_csv(result, timings): the header and the shard's rows.
std::string batch_shard_csv(const BatchResult& result, const std::string& fingerprint,
                            bool timings);

struct ShardFile {
  std::string name;  // for messages (the path)
  std::string text;
};
struct MergedBatch {
  std::string csv;  // the header and every run's row, by index
  long shards = 0;
  BatchStatistics statistics;  // over the rows' status and MSSRE, as the one-process summary's
};
// The shards' rows, by index, under their header: the CSV of the batch run in one process,
// byte for byte. Refuses (std::invalid_argument, one line naming the files) a file that is
// not a shard, shards of different batches or columns or counts, a shard given twice, a shard
// missing, and a row out of its place (an edited or cut file).
MergedBatch merge_batch_shards(const std::vector<ShardFile>& files);

}  // namespace tvsolve
