// A run and what to write about it: the RunSpec (problem, stepper, backend,
// noise, Δ, span, window) and the outputs a front end produces. `tvsolve run`'s
// flags, a TOML experiment file (experiment_file.hpp) and Python's
// tvsolve.run(...) all describe a run this way.
#pragma once

#include "tvsolve/run_spec.hpp"

#include <string>

namespace tvsolve {

struct RunOutputs {
  std::string trace;         // CSV trace, `k,t,residual` (empty: none)
  bool trace_state = false;  // also x_k in the trace
  std::string json;          // the summary and the parameters as JSON (empty: none)
  std::string plot;          // the residual against t, FILE.png or FILE.svg (empty: none)
};

struct Experiment {
  RunSpec spec;
  RunOutputs outputs;
};

}  // namespace tvsolve
