#include "tvsolve/report/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace tvsolve {

ProgressLine::ProgressLine(std::ostream& out, bool enabled) : out_(out), enabled_(enabled) {}

bool ProgressLine::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void ProgressLine::on_start(const Problem&, const SimulateOptions& options) {
  total_ = options.sample_count();
  start_ = Clock::now();
  last_ = start_ - std::chrono::seconds(1);  // the first sample is shown at once
}

void ProgressLine::on_sample(const Sample& sample, const Eigen::VectorXd&) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - last_ < std::chrono::milliseconds(200) && sample.k + 1 != total_) return;
  last_ = now;
  std::ostringstream line;
  line << "\rtvsolve: sample " << sample.k + 1 << '/' << total_ << " ("
       << (100 * (sample.k + 1)) / std::max(total_, 1L) << "%), t = " << std::setprecision(4)
       << sample.t << ", residual " << std::scientific << std::setprecision(2) << sample.residual
       << std::defaultfloat;
  if (sample.iterations > 0) line << ", " << sample.iterations << " iterations";
  line << ", " << std::fixed << std::setprecision(1)
       << std::chrono::duration<double>(now - start_).count() << " s\033[K";
  out_ << line.str() << std::flush;
  written_ = true;
}

void ProgressLine::on_finish(const Summary&) {
  if (written_) out_ << '\n' << std::flush;
  written_ = false;
}

}  // namespace tvsolve
