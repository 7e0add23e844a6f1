// An experiment's progress (experiments/progress.hpp: the compute step counts
// its runs, without I/O) drawn as a report::ProgressBar with rate and ETA on
// stderr — on a terminal only, so that pipes, logs and CI stay silent.
#pragma once

#include "tvsolve/experiments/progress.hpp"
#include "tvsolve/report/progress_bar.hpp"

#include <string>
#include <utility>

namespace tvsolve::cli {

class ExperimentProgress {
 public:
  explicit ExperimentProgress(std::string label, std::string unit = "runs")
      : bar_(std::move(label), 0, std::move(unit)) {}
  // The callback to hand the compute step; valid while this object lives.
  experiments::Progress callback() {
    return [this](long done, long total) {
      bar_.set_total(total);
      bar_.advance(done - bar_.done());
    };
  }
  // Erases the bar's line (before the report is printed).
  void finish() { bar_.finish(); }

 private:
  report::ProgressBar bar_;
};

}  // namespace tvsolve::cli
