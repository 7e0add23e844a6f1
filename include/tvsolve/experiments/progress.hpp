// How an experiment's compute step tells its caller how far it is, without
// doing any I/O itself: after each run, the runs done and the runs in all.
// The CLI draws it as a report::ProgressBar on a terminal; a library caller
// may log it, or pass nothing.
#pragma once

#include <functional>

namespace tvsolve::experiments {

using Progress = std::function<void(long done, long total)>;

// Counts one compute call's runs against the total it announced.
class RunCounter {
 public:
  RunCounter(const Progress& progress, long total) : progress_(progress), total_(total) {}
  // `runs` more are done.
  void operator()(long runs = 1) {
    done_ += runs;
    if (progress_) progress_(done_, total_);
  }
  long done() const { return done_; }

 private:
  const Progress& progress_;
  long total_;
  long done_ = 0;
};

}  // namespace tvsolve::experiments
