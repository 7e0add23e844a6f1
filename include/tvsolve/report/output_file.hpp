// An output file that is either absent or complete.
//
// The content goes to a temporary with a unique name in the target's folder
// (created with O_EXCL, never a fixed FILE.tmp, so two writers never share
// one), is flushed to disk (fsync), and is renamed onto the target, whose
// folder is then synced. The target is checked before any work: its folder
// must exist and be writable, and a target that is a directory, symbolic
// link, FIFO, socket or device is refused, never replaced. A temporary that
// is not committed is removed by the destructor (an exception, a failed run)
// and, from a signal handler, by remove_temporaries_now().
#pragma once

#include "tvsolve/input_file.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tvsolve::report {

// A check or a write of an output file failed: one line naming the file and
// the reason the system gave (errno's text).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The path cannot take the file at all (its folder is missing or read-only, it
// is a directory or a symlink, …): found before any content is written, so a
// command reports it as bad input.
class UnusableOutputPath : public OutputError {
 public:
  using OutputError::OutputError;
};

// Throws UnusableOutputPath unless `path` can be written as a regular file, by
// creating and removing a temporary beside it; `what` names the file in the
// message ("trace file 'out/t.csv': folder 'out' does not exist").
void check_output_path(const std::string& path, const std::string& what = "output file");

class OutputFile {
 public:
  // Checks `path` and creates its temporary. Throws UnusableOutputPath.
  explicit OutputFile(std::string path, std::string what = "output file");
  ~OutputFile();  // removes the temporary unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Buffered; throws OutputError on a failed write (a full disk, an I/O error).
  void write(std::string_view data);
  // Flushes, syncs and renames the temporary onto the path. Throws OutputError;
  // the temporary is then removed and the path left as it was.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temporary_; }
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  void flush();
  [[noreturn]] void fail(const std::string& doing, int error);
  void discard() noexcept;

  std::string path_, what_, temporary_;
  std::string buffer_;
  std::uint64_t bytes_ = 0;
  int fd_ = -1;
  int slot_ = -1;  // in the table of temporaries a signal handler removes
};

// Removes every temporary an OutputFile has open. Async-signal-safe (unlink
// only): a handler of SIGINT/SIGTERM calls it before the process dies.
void remove_temporaries_now() noexcept;

// Checks a file stem that is joined to an output folder (a study's --name):
// non-empty, no '/', no leading '.' (so neither "." nor ".."), no control
// characters, at most 200 bytes — so that FOLDER/STEM.csv stays inside the
// folder. Returns it; throws std::invalid_argument naming `what` otherwise.
const std::string& checked_file_stem(const std::string& stem, const std::string& what = "--name");

// Inputs are read by tvsolve::read_file (input_file.hpp), here too.
using ::tvsolve::read_file;

// Bytes free for an unprivileged writer in the folder of `path`; -1 when unknown.
double free_bytes_beside(const std::string& path);

}  // namespace tvsolve::report
