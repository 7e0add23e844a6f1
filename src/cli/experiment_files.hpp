// Experiment files for `tvsolve run`, with or without TOML support built in.
#pragma once

#include "tvsolve/experiment.hpp"
#include "tvsolve/plugins.hpp"

#include <string>

namespace tvsolve::cli {

// The experiment of a TOML file, and the TOML of an experiment; both throw
// std::invalid_argument when this build has no TOML support.
Experiment load_experiment(const std::string& path, const Plugins& plugins);
std::string experiment_toml(const Experiment& experiment, const Plugins& plugins);

}  // namespace tvsolve::cli
