#include "tvsolve/experiments/batch_shards.hpp"

#include "tvsolve/c_locale.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/version.hpp"

#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace tvsolve {
namespace {

// The most shards, and runs, a shard's line may name: a batch has at most 1e9 runs (run_batch).
constexpr std::uint64_t kMostRuns = 1000000000;

// A field of the canonical text: its length, then its bytes (so no value can mimic another).
std::string field(const std::string& text) { return std::to_string(text.size()) + ":" + text; }

std::string hex_hash(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  char out[17];
  c_snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(hash));
  return out;
}

struct Shard {
  const ShardFile* file = nullptr;
  long shard = 0, shards = 0, total = 0;
  std::string fingerprint, columns;
  std::vector<std::string> rows;
};

// "# tvsolve batch shard K/N of TOTAL runs, batch FINGERPRINT": false where it is not that.
bool parse_header(const std::string& line, Shard& shard) {
  const std::string prefix = "# tvsolve batch shard ";
  if (line.rfind(prefix, 0) != 0) return false;
  const auto slash = line.find('/', prefix.size());
  const auto of = line.find(" of ", slash == std::string::npos ? 0 : slash);
  const auto runs = line.find(" runs, batch ", of == std::string::npos ? 0 : of);
  if (slash == std::string::npos || of == std::string::npos || runs == std::string::npos)
    return false;
  std::uint64_t k = 0, n = 0, total = 0;
  const auto count = [&](std::size_t from, std::size_t to, std::uint64_t& value) {
    return count_fault(line.substr(from, to - from), kMostRuns, value).empty();
  };
  if (!count(prefix.size(), slash, k) || !count(slash + 1, of, n) || !count(of + 4, runs, total))
    return false;
  shard.shard = static_cast<long>(k);
  shard.shards = static_cast<long>(n);
  shard.total = static_cast<long>(total);
  shard.fingerprint = line.substr(runs + 13);
  return k >= 1 && k <= n && shard.fingerprint.size() == 16 &&
         shard.fingerprint.find_first_not_of("0123456789abcdef") == std::string::npos;
}

Shard read_shard(const ShardFile& file) {
  Shard shard;
  shard.file = &file;
  const std::string& text = file.text;
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const auto end = text.find('\n', at);
    if (end == std::string::npos)
      throw std::invalid_argument(file.name + ": its last line has no end (a cut file?)");
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  if (lines.empty() || !parse_header(lines[0], shard))
    throw std::invalid_argument(
        file.name + ": not a shard of a batch (its first line is not '# tvsolve batch shard K/N "
                    "of TOTAL runs, batch FINGERPRINT', which `tvsolve batch --shard K/N "
                    "--out FILE` writes)");
  if (lines.size() < 2 || lines[1].rfind("index,seed,", 0) != 0)
    throw std::invalid_argument(file.name + ": no 'index,seed,...' header under its first line");
  shard.columns = lines[1];
  shard.rows.assign(lines.begin() + 2, lines.end());
  return shard;
}

std::string name(long shard, long shards) {
  return std::to_string(shard) + "/" + std::to_string(shards);
}

// A row's status and MSSRE, read back (the MSSRE has 17 digits: exactly), for the statistics.
BatchRun read_run(const std::string& row) {
  BatchRun run;
  const auto last = row.rfind(',');
  const auto before = row.rfind(',', last - 1);
  const std::string status = row.substr(before + 1, last - before - 1);
  for (int s = 0; s <= static_cast<int>(RunStatus::OutOfMemory); ++s)
    if (status == to_string(static_cast<RunStatus>(s)))
      run.summary.status = static_cast<RunStatus>(s);
  run.summary.mssre = c_strtod(row.c_str() + last + 1, nullptr);
  return run;
}

}  // namespace

BatchSlice parse_shard(const std::string& text) {
  const std::string what = "shard '" + text + "'";
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument(what + ": expected K/N, the K-th of N shards (1 <= K <= N)");
  std::uint64_t k = 0, n = 0;
  const std::string k_fault = count_fault(text.substr(0, slash), kMostRuns, k);
  const std::string n_fault = count_fault(text.substr(slash + 1), kMostRuns, n);
  if (!k_fault.empty() || !n_fault.empty())
    throw std::invalid_argument(what + ": " + (k_fault.empty() ? n_fault : k_fault) +
                                "; expected K/N, the K-th of N shards (1 <= K <= N)");
  if (n < 1 || k < 1 || k > n)
    throw std::invalid_argument(what + ": K counts from 1 to N (1-based, as Slurm's --array=1-N)");
  return {static_cast<long>(k) - 1, static_cast<long>(n)};
}

std::string batch_description_text(const BatchSpec& spec) {
  std::string text = "tvsolve " + field(kVersion) + "\n" + description_text(spec.base);
  for (const auto& [key, value] : spec.settings.entries())
    text += "setting " + field(key) + " " + field(value) + "\n";
  for (const GridAxis& axis : spec.grid) {
    text += "grid " + field(axis.key);
    for (const std::string& value : axis.values) text += " " + field(value);
    text += "\n";
  }
  return text + "runs " + std::to_string(spec.runs) + "\n";
}

std::string batch_fingerprint(const BatchSpec& spec) {
  return hex_hash(batch_description_text(spec));
}

std::string batch_shard_csv(const BatchResult& result, const std::string& fingerprint,
                            bool timings) {
  return "# tvsolve batch shard " + name(result.slice.first + 1, result.slice.stride) + " of " +
         std::to_string(result.total) + " runs, batch " + fingerprint + "\n" +
         batch_csv(result, timings);
}

MergedBatch merge_batch_shards(const std::vector<ShardFile>& files) {
  if (files.empty()) throw std::invalid_argument("batch-merge: no shard files given");
  std::vector<Shard> shards;
  for (const ShardFile& file : files) shards.push_back(read_shard(file));
  const Shard& first = shards.front();
  std::map<long, const Shard*> by_number;  // not a vector: N comes from the files
  for (const Shard& s : shards) {
    const std::string both = s.file->name + " and " + first.file->name;
    if (s.fingerprint != first.fingerprint || s.total != first.total)
      throw std::invalid_argument(both + " are shards of different batches (batch " +
                                  s.fingerprint + " vs " + first.fingerprint +
                                  "): only the shards of one description merge");
    if (s.shards != first.shards)
      throw std::invalid_argument(both + " cut the batch differently (shard " +
                                  name(s.shard, s.shards) + " vs " +
                                  name(first.shard, first.shards) + ")");
    if (s.columns != first.columns)
      throw std::invalid_argument(both + " have different columns ('" + s.columns + "' vs '" +
                                  first.columns + "'): give every shard --timings, or none");
    const Shard*& slot = by_number[s.shard];
    if (slot)
      throw std::invalid_argument(slot->file->name + " and " + s.file->name + " are both shard " +
                                  name(s.shard, s.shards) + ": give each shard once");
    slot = &s;
  }
  std::string missing;
  const long missing_count = first.shards - static_cast<long>(by_number.size());
  for (long k = 1, named = 0; k <= first.shards && named < 5 && missing_count > 0; ++k)
    if (by_number.count(k) == 0) {
      missing += (missing.empty() ? "" : ", ") + name(k, first.shards);
      ++named;
    }
  if (missing_count > 0)
    throw std::invalid_argument(
        (missing_count == 1 ? "shard " + missing + " is missing"
                            : std::to_string(missing_count) + " shards are missing: " + missing +
                                  (missing_count > 5 ? ", ..." : "")) +
        " (" + std::to_string(shards.size()) + " of " + std::to_string(first.shards) + " given)");
  // Each row where its shard holds it: the index K − 1 + j·N as its j-th.
  for (const Shard& s : shards) {
    const BatchSlice slice{s.shard - 1, s.shards};
    const long expected = slice.count(s.total);
    if (static_cast<long>(s.rows.size()) != expected)
      throw std::invalid_argument(s.file->name + ": " + std::to_string(s.rows.size()) +
                                  " rows where shard " + name(s.shard, s.shards) + " of " +
                                  std::to_string(s.total) + " runs has " +
                                  std::to_string(expected) + " (an edited or cut file)");
    for (long j = 0; j < expected; ++j) {
      const std::string& row = s.rows[static_cast<std::size_t>(j)];
      const std::string index = std::to_string(slice.index(j));
      if (row.compare(0, index.size() + 1, index + ",") != 0)
        throw std::invalid_argument(s.file->name + ", line " + std::to_string(j + 3) +
                                    ": shard " + name(s.shard, s.shards) + " has run " + index +
                                    " there, not '" + row.substr(0, row.find(',')) +
                                    "' (an edited file)");
    }
  }
  MergedBatch merged;
  merged.shards = first.shards;
  merged.csv = first.columns + "\n";
  BatchResult result;
  result.runs.reserve(static_cast<std::size_t>(first.total));
  for (long index = 0; index < first.total; ++index) {
    const Shard& s = *by_number.at(index % first.shards + 1);
    const std::string& row = s.rows[static_cast<std::size_t>(index / first.shards)];
    merged.csv += row + "\n";
    // With --timings the MSSRE is the column before the last.
    result.runs.push_back(read_run(first.columns.size() > 6 &&
                                           first.columns.compare(first.columns.size() - 6, 6,
                                                                 ",actpu") == 0
                                       ? row.substr(0, row.rfind(','))
                                       : row));
  }
  merged.statistics = statistics(result);
  return merged;
}

}  // namespace tvsolve
