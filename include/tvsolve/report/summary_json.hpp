// A run's summary and its description as JSON (`tvsolve run --json`, tvsolve.run(json=…)).
// The description is written through the run's field list (run_description.hpp), keyed as in
// a TOML experiment file.
#pragma once

#include "tvsolve/experiment.hpp"

#include <string>

namespace tvsolve::report {

// {"key": value, …} of every field `experiment` gives, settings typed by their schemas.
std::string experiment_json(const Experiment& experiment, const Plugins& plugins,
                            const std::string& indent = "  ");
// The summary, the parameters (experiment_json) and the version.
std::string summary_json(const Experiment& experiment, const Summary& summary,
                         const Plugins& plugins);

}  // namespace tvsolve::report
