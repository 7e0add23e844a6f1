// Reading an input file whole — an experiment file, a checkpoint, a trace — from a
// regular file of bounded size, so that `tvsolve run /dev/zero`, a FIFO nobody writes or a
// directory is refused with one line instead of reading until memory runs out, waiting
// forever, or reading as empty.
#pragma once

#include <cstdint>
#include <string>

namespace tvsolve {

// The whole content of a regular file, at most `max_bytes`. Throws std::invalid_argument
// naming `what` and the reason (missing, a directory, a device or FIFO, too large,
// unreadable). A FIFO is refused without waiting for a writer.
std::string read_file(const std::string& path, std::uint64_t max_bytes,
                      const std::string& what = "file");

// The largest experiment file read (an x0 of 10⁷ unknowns is about 250 MB of TOML).
constexpr std::uint64_t kMaxExperimentBytes = 1ull << 28;
// The largest trace read back (`tvsolve plot`): 10⁷ samples are about 600 MB of CSV.
constexpr std::uint64_t kMaxTraceBytes = 1ull << 30;

}  // namespace tvsolve
