// An Observer that writes the trace as CSV: header `k,t,residual,iterations`
// (then, when asked, x_0 … x_{n−1}), one row per sample, 17 significant
// digits; `iterations` are those of the sample's linear solve (0 for direct
// backends). A problem with residual parts (Problem::residual_parts: a pose
// task's position_error, orientation_error) adds one column per part after
// `iterations`, the part's norm, from one more evaluation at (x_k, t_k).
//
// Rows go to a unique temporary beside FILE (report::OutputFile); on_finish
// syncs it and renames it to FILE, so FILE is either absent or complete — also
// after a run that stopped early (it then holds the samples computed before
// the stop). The path is checked when the writer is made, before any work.
#pragma once

#include "tvsolve/experiment.hpp"

#include "tvsolve/report/output_file.hpp"
#include "tvsolve/simulate.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

class CsvTraceWriter final : public Observer {
 public:
  // Throws report::OutputError if FILE cannot be written (missing folder, a
  // directory, a symlink, a FIFO, no permission).
  explicit CsvTraceWriter(std::string path, bool with_state = false);

  // The state is written only up to this many unknowns (a 10⁶-state row is 24 MB).
  static constexpr long kMaxStateColumns = 10000;
  // Throws std::invalid_argument, with the row size, above kMaxStateColumns.
  static void check_state_columns(long unknowns);
  ~CsvTraceWriter() override;  // removes the temporary if the run never finished

  void on_start(const Problem& problem, const SimulateOptions& options) override;
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  // Throws report::OutputError when the file cannot be completed (a full disk).
  void on_finish(const Summary& summary) override;

  const std::string& path() const { return file_->path(); }
  long rows() const { return rows_; }

  // Bytes of one row of `columns` numbers, as an estimate for size checks
  // (17 significant digits, sign, point and exponent: at most 24 each).
  static double row_bytes(long columns) { return 24.0 * static_cast<double>(columns) + 1.0; }

 private:
  std::unique_ptr<report::OutputFile> file_;
  bool with_state_;
  const Problem* problem_ = nullptr;  // set by on_start when the problem has residual parts
  std::vector<ResidualPart> parts_;
  Evaluation eval_;
  long rows_ = 0;
  std::string line_;
};

// The trace of samples first … count−1, refused up front (std::invalid_argument) when it would
// not fit the work budget or the free space of its folder.
void check_trace_size(const RunOutputs& outputs, const SimulateOptions& options,
                      const Problem& problem, long first);

}  // namespace tvsolve
