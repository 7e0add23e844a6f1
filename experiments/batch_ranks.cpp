#include "tvsolve/experiments/batch_ranks.hpp"

#include "tvsolve/experiments/batch_shards.hpp"
#include "tvsolve/process_gather.hpp"
#include "tvsolve/run_checks.hpp"

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

namespace tvsolve {
namespace {

// What a rank sends of each run: exact doubles, as the bytes of one build on every rank.
struct Sent {
  long index;
  int status;
  double mssre, actpu;
};

std::string agreed_text(const BatchSpec& spec) {
  return batch_description_text(spec) + "slice " + std::to_string(spec.slice.first) + " " +
         std::to_string(spec.slice.stride) + "\n";
}

// The first line where `mine` differs from `first`, both named.
std::string first_difference(const std::string& mine, const std::string& first) {
  std::size_t at = 0;
  while (at < mine.size() && at < first.size() && mine[at] == first[at]) ++at;
  const auto line = [at](const std::string& text) {
    const auto start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const auto from = start == std::string::npos || at == 0 ? 0 : start + 1;
    return "'" + text.substr(from, text.find('\n', from) - from) + "'";
  };
  return line(mine) + " vs " + line(first);
}

}  // namespace

void agree_on_batch(const ProcessGroup& processes, const BatchSpec* mine,
                    std::exception_ptr refused) {
  if (processes.size > 1) {
    const std::string own = mine ? agreed_text(*mine) : "";
    const std::string first = processes.broadcast(processes.rank == 0 ? own : "");
    if (processes.rank != 0 && mine && !first.empty() && first != own && !refused)
      refused = std::make_exception_ptr(RanksError(
          "the MPI ranks run different batches: rank " + std::to_string(processes.rank) +
          "'s differs from rank 0's (" + first_difference(own, first) + ")"));
  }
  stop_if_any_refused(processes, refused);
}

BatchResult run_batch_on_ranks(const Plugins& plugins, const BatchSpec& spec,
                               const ProcessGroup& processes) {
  if (processes.size <= 1) return run_batch(plugins, spec);
  const auto start = std::chrono::steady_clock::now();
  BatchSpec share = spec;
  share.slice = spec.slice.part(processes.rank, processes.size);
  BatchResult result;
  std::exception_ptr failed;
  try {
    result = run_batch(plugins, share);
  } catch (...) {
    failed = std::current_exception();
  }
  stop_if_any_refused(processes, failed);  // no rank is left waiting in the gather

  std::string sent(sizeof(int), '\0');
  std::memcpy(&sent[0], &result.threads, sizeof(int));
  for (const BatchRun& run : result.runs) {
    const Sent one{run.index, static_cast<int>(run.summary.status), run.summary.mssre,
                   run.summary.actpu};
    sent.append(reinterpret_cast<const char*>(&one), sizeof one);
  }
  const std::vector<std::string> texts = gather(processes, sent);
  if (processes.rank != 0) return result;

  BatchResult all = result;
  all.slice = spec.slice;
  all.ranks = processes.size;
  all.threads = 0;
  all.runs.assign(static_cast<std::size_t>(spec.slice.count(result.total)), BatchRun{});
  std::vector<bool> filled(all.runs.size(), false);
  for (int from = 0; from < processes.size; ++from) {
    const std::string& text = texts[static_cast<std::size_t>(from)];
    if (text.size() < sizeof(int) || (text.size() - sizeof(int)) % sizeof(Sent) != 0)
      throw std::logic_error("batch: rank " + std::to_string(from) + " sent a malformed result");
    int threads = 0;
    std::memcpy(&threads, text.data(), sizeof(int));
    all.threads += threads;
    for (std::size_t at = sizeof(int); at < text.size(); at += sizeof(Sent)) {
      Sent one{};
      std::memcpy(&one, text.data() + at, sizeof one);
      const long position = (one.index - spec.slice.first) / spec.slice.stride;
      if (position < 0 || position >= static_cast<long>(all.runs.size()) ||
          filled[static_cast<std::size_t>(position)])
        throw std::logic_error("batch: rank " + std::to_string(from) + " sent run " +
                               std::to_string(one.index) + ", not its own");
      filled[static_cast<std::size_t>(position)] = true;
      BatchRun& run = all.runs[static_cast<std::size_t>(position)];
      run.index = one.index;
      run.seed = spec.base.seed + static_cast<std::uint64_t>(one.index % spec.runs);
      run.point = grid_point(spec.grid, static_cast<std::size_t>(one.index / spec.runs));
      run.summary.status = static_cast<RunStatus>(one.status);
      run.summary.mssre = one.mssre;
      run.summary.actpu = one.actpu;
    }
  }
  for (bool done : filled)
    if (!done) throw std::logic_error("batch: a run of the slice came back from no rank");
  all.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return all;
}

}  // namespace tvsolve
