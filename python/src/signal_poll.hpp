// Ctrl-C during a run from Python (SimulateOptions::poll).
#pragma once

#include "tvsolve/simulate.hpp"

#include <pybind11/pybind11.h>

#include <memory>

namespace tvsolve::python {

namespace py = pybind11;

// Lets Ctrl-C stop a long run: the driver asks, every 50 ms of the run (SimulateOptions::poll,
// by time: a sample of a large problem takes seconds, of a small one microseconds), whether
// Python has a signal pending; when its handler raised, the run stops (RunStatus::Interrupted)
// and the exception is kept, to be raised with the result so far.
class SignalPoll {
 public:
  void install(SimulateOptions& options) {
    options.poll = [this] {
      if (error_) return true;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() == 0) return false;
      error_ = std::make_unique<py::error_already_set>();
      return true;
    };
  }
  bool raised() const { return error_ != nullptr; }
  // Raises the kept exception (KeyboardInterrupt) with `result`, the run so far, as its
  // attribute `result`.
  [[noreturn]] void rethrow(py::object result) {
    py::setattr(error_->value(), "result", std::move(result));
    throw std::move(*error_);
  }

 private:
  std::unique_ptr<py::error_already_set> error_;
};

}  // namespace tvsolve::python
