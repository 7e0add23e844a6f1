// Every file a command will write, declared before any work and checked together: a path
// given twice (a checkpoint that is also the trace, a JSON summary onto the file a run
// resumes from), an output onto one of the command's inputs, an empty path, a directory, a
// missing or read-only folder, a report folder that is a file — each refused in one line naming
// both sides, before the first sample. The writes themselves go through OutputFile (atomic, the mode of a replaced file kept).
#pragma once

#include <string>
#include <vector>

namespace tvsolve::report {

class OutputPlan {
 public:
  // `role` names the output in messages ("--trace", "checkpoint file"); an empty `path` means
  // the output is not asked for and is skipped. check() tries each path by creating and removing
  // a temporary beside it, except with `opened_at_once`: an output whose writer opens it right
  // after the check (a trace), which that open checks.
  OutputPlan& output(const std::string& role, const std::string& path,
                     bool opened_at_once = false);
  // A folder the command creates where missing (a report's folder) and writes files into; an
  // empty `path` is refused. check() refuses a path that is not a folder, or whose nearest
  // existing folder (itself, or the ancestor it would be made in) cannot be written.
  OutputPlan& folder(const std::string& role, const std::string& path);
  // A file the command reads, which no output may replace.
  OutputPlan& input(const std::string& role, const std::string& path);
  // Throws UnusableOutputPath (output_file.hpp) or std::invalid_argument, one line.
  void check() const;

 private:
  struct Entry {
    std::string role, path;
    bool probe = true;
    bool folder = false;
  };
  std::vector<Entry> outputs_, inputs_;
};

}  // namespace tvsolve::report
