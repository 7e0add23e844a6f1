// A progress line for long runs, on a terminal only:
//   tvsolve: sample 12/50 (24%), t = 0.11, residual 3.1e-02, 27 iterations, 3.4 s
// rewritten in place at most five times a second and ended with a newline
// when the run finishes. Off (silent) when the stream is not a terminal, so
// pipes, files and tests see nothing of it.
#pragma once

#include "tvsolve/simulate.hpp"

#include <chrono>
#include <ostream>

namespace tvsolve {

class ProgressLine final : public Observer {
 public:
  // Writes to `out` when `enabled`; ProgressLine(std::cerr, stderr_is_terminal()).
  ProgressLine(std::ostream& out, bool enabled);
  static bool stderr_is_terminal();

  void on_start(const Problem& problem, const SimulateOptions& options) override;
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  void on_finish(const Summary& summary) override;

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  const bool enabled_;
  long total_ = 0;
  bool written_ = false;
  Clock::time_point start_, last_;
};

}  // namespace tvsolve
