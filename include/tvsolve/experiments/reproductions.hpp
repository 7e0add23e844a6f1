// The reproductions of the seed papers by name: what `tvsolve reproduce NAME`, Python's
// tvsolve.reproduce(name) and the tests iterate, so that a new reproduction is one entry here,
// not a command, a binding and a test wired by hand. Each entry declares the settings a user
// may change (a Schema: its flags, keywords and checks) and runs compute → assess → render.
#pragma once

#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/progress.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/report/report.hpp"
#include "tvsolve/simulate.hpp"

#include <functional>
#include <string>
#include <vector>

namespace tvsolve::experiments {

// What one reproduction produced.
struct ReproductionOutcome {
  report::Report report;
  std::vector<Claim> claims;
  // The status a program exits with: the first run that failed where a failed run is an error
  // (Table I); Completed where failed runs are results of the experiment (the tracking tasks).
  RunStatus status = RunStatus::Completed;
};

struct Reproduction {
  std::string name;         // "table1", "puma560", …
  std::string description;  // one line, for --help and `tvsolve list`
  std::string out;          // the default report folder
  Schema settings;          // backend, seed, and the reproduction's own (table1's gain)
  std::function<ReproductionOutcome(const Plugins&, const Settings&, const Progress&)> run;
};

// In the order `tvsolve reproduce --help` lists them.
const std::vector<Reproduction>& reproductions();
// Throws std::invalid_argument naming the nearest known name.
const Reproduction& find_reproduction(const std::string& name);
// `name` with `settings` (checked against its schema first): compute, assess, render.
ReproductionOutcome reproduce(const Plugins& plugins, const std::string& name,
                              const Config& settings = {}, const Progress& progress = {});

}  // namespace tvsolve::experiments
