// A checkpoint: the whole description of a run (RunSpec) and its progress
// (RunState), as versioned text, so that `tvsolve run --resume FILE`
// continues a run with no other flag and computes exactly what the run would
// have computed had it not stopped.
//
// The text is one record per line, `KEY VALUE…`; names and setting values are
// percent-encoded (no blank or control byte survives as is), every double is
// a C99 hex float (%a: exact, so a resumed run is bit-identical), and the last
// line `end HASH` carries the FNV-1a hash of everything before it, so that a
// truncated or edited file is refused, not half-read. Writing it atomically is
// the caller's part (report::OutputFile): a crash during a write leaves the
// previous checkpoint as it was.
#pragma once

#include "tvsolve/run_spec.hpp"

#include <cstdint>
#include <string>

namespace tvsolve {

// The version written and read. Version 2: the description through the run's field list
// (records named as TOML's keys: `gains`, not `stepper-setting`; the window as a vector) and
// `max-solver-iterations` (Summary::max_solver_iterations), without which a resumed summary
// could differ from the uninterrupted run's. Version 3: `divergence-growth` and
// `residual-scale` (RunState::residual_scale), the scale the divergence rule measures against.
// Older files are refused by their version line.
constexpr int kCheckpointVersion = 3;

struct Checkpoint {
  RunSpec spec;    // its options' interrupt and checkpoint hooks are not saved
  long every = 0;  // the run's checkpoint cadence, kept for a resumed run
  RunState progress;
};

std::string format_checkpoint(const Checkpoint& checkpoint);

// Throws std::invalid_argument, one line naming `origin` (the file), the line
// number and what is wrong: an unknown version, a missing or repeated record,
// a malformed number, a hash that does not match, a version-1 file of an
// iterative run (above).
Checkpoint parse_checkpoint(const std::string& text, const std::string& origin = "checkpoint");

// The line that ends a checkpoint whose other lines are `body`: "end HASH\n",
// HASH the FNV-1a hash of `body` in 16 hex digits (for tools and tests that
// write a checkpoint by hand).
std::string checkpoint_end_line(const std::string& body);

// The canonical text of a run's description: the checkpoint of the run before
// its first sample (every field of the spec, doubles exact), so that two specs
// give the same text exactly when they describe the same run — setting values
// compared as written. How the ranks of an MPI run check that they run one
// description; parse_description reads it back.
std::string description_text(const RunSpec& spec);
RunSpec parse_description(const std::string& text);
// The FNV-1a hash of description_text.
std::uint64_t description_hash(const RunSpec& spec);
// Where `mine` differs from `other`: the first field that does, both values named
// ("stepper 'znn' vs 'nri'", mine first); empty when they describe the same run.
std::string description_difference(const RunSpec& mine, const RunSpec& other);

// The largest checkpoint file read (a state of 10⁷ unknowns is ~250 MB of text).
constexpr unsigned long long kMaxCheckpointBytes = 1ull << 30;

}  // namespace tvsolve
