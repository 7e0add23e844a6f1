// An Observer that writes the trace as CSV: header `k,t,residual,iterations`
// (then, when asked, x_0 … x_{n−1}), one row per sample, 17 significant
// digits; `iterations` are those of the sample's linear solve (0 for direct
// backends).
//
// Rows go to FILE.tmp; on_finish renames it to FILE, so FILE is either absent
// or complete — also after a run that stopped early (it then holds the samples
// computed before the stop).
#pragma once

#include "tvsolve/simulate.hpp"

#include <fstream>
#include <string>

namespace tvsolve {

class CsvTraceWriter final : public Observer {
 public:
  // Throws std::runtime_error if FILE.tmp cannot be opened.
  explicit CsvTraceWriter(std::string path, bool with_state = false);

  // The state is written only up to this many unknowns (a 10⁶-state row is 24 MB).
  static constexpr long kMaxStateColumns = 10000;
  // Throws std::invalid_argument, with the row size, above kMaxStateColumns.
  static void check_state_columns(long unknowns);
  ~CsvTraceWriter() override;  // removes FILE.tmp if the run never finished

  void on_start(const Problem& problem, const SimulateOptions& options) override;
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  void on_finish(const Summary& summary) override;

 private:
  std::string path_, tmp_path_;
  bool with_state_;
  bool finished_ = false;
  std::ofstream out_;
};

}  // namespace tvsolve
