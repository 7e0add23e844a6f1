// A progress bar on stderr for long runs, studies and batches: one line with
// the count, the rate and the time left, redrawn in place. It draws only when
// stderr is a terminal, so pipes, log files and CI stay silent.
#pragma once

#include "tvsolve/simulate.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace tvsolve::report {

// True when stderr is a terminal and TERM is not "dumb": where a bar may draw.
bool stderr_is_terminal();

// The line a bar draws, e.g. "run [#########.........] 4200/10000 samples  2.1e+03 samples/s
// ETA 2.8 s"; `total` ≤ 0 draws no bar and no ETA. `width` bounds the line (0: no bound).
std::string progress_line(const std::string& label, long done, long total, const std::string& unit,
                          double seconds, int width = 0);

class ProgressBar {
 public:
  // `delay`: nothing is drawn before that many seconds, so that short work does not flash a bar.
  ProgressBar(std::string label, long total, std::string unit, bool enabled = stderr_is_terminal(),
              double delay_seconds = 0.5);
  ~ProgressBar();  // finish()
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Safe to call from several threads; redraws at most ten times a second.
  void advance(long n = 1);
  void set_total(long total);
  // Text drawn after the rate and the time left (e.g. a run's residual and iterations), when
  // the terminal is wide enough for all of it.
  void set_detail(std::string detail);
  // Erases the line, if one was drawn. Further advances draw nothing.
  void finish();
  bool enabled() const { return enabled_; }
  long done() const { return done_.load(); }
  // A callback told (done, total) — an experiment's Progress, a batch's — that draws it on this
  // bar; valid while the bar lives.
  std::function<void(long done, long total)> tracker();

 private:
  void draw(std::chrono::steady_clock::time_point now);
  std::string label_, unit_, detail_;
  std::atomic<long> total_;
  std::atomic<long> done_{0};
  bool enabled_;
  bool drawn_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, next_draw_;
  std::mutex mutex_;
};

// What a run's bar shows after the time left: "res 3.10e-02  27 iter", the residual of the
// last sample and the iterations of its linear solve (iterative backends).
std::string run_progress_detail(const Sample& sample);

// Shows the samples of one run on a ProgressBar labelled `label`, with run_progress_detail.
class RunProgress final : public Observer {
 public:
  explicit RunProgress(std::string label = "run", bool enabled = stderr_is_terminal());
  void on_start(const Problem& problem, const SimulateOptions& options) override;
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  void on_finish(const Summary& summary) override;

 private:
  std::string label_;
  bool enabled_;
  std::unique_ptr<ProgressBar> bar_;
};

}  // namespace tvsolve::report
