// Experiments as files: a run described in TOML, whose keys mirror the flags
// of `tvsolve run` (docs/toml.md):
//
//     problem = "paper-linear"      stepper = "mni"      backend = "cod"
//     dt = 0.01   tf = 10.0   window = [1.0, 4.0]   noise = ["constant:200"]
//     trace = "mni.csv"
//     plugins = ["build/libmine.so"]       (plugin files, relative to the file's folder)
//     [gains]     theta = 0.25
//     [settings]  m = 10   n = 11          ([backend-settings] for the backend)
//
// The layer tvsolve::experiment_file. Built without toml++, each function throws
// std::invalid_argument saying so; with it, TVSOLVE_HAVE_TOML is defined for its users.
#pragma once

#include "tvsolve/experiment.hpp"
#include "tvsolve/plugins.hpp"

#include <string>

namespace tvsolve {

// Reads an experiment from TOML text; `source` names it in errors. Unset keys
// keep RunSpec's defaults. The names are looked up and each table is checked
// against its plugin's schema in `plugins`. Throws std::invalid_argument with
// one line "SOURCE:LINE:COLUMN: what is wrong" — an unknown key names the
// nearest valid one.
Experiment parse_experiment(const std::string& text, const std::string& source,
                            const Plugins& plugins);
// The same from a file; also throws std::invalid_argument when it cannot be read. The files
// of its `plugins = [...]` (paths relative to the file's folder) must be loaded into
// `plugins` already (plugin_loader.hpp); an unloaded one is an error naming it.
Experiment read_experiment_file(const std::string& path, const Plugins& plugins);
// read_experiment_file, after loading the files of its `plugins = [...]` into `plugins` (what
// `tvsolve run FILE` does); a refused plugin is an error at its place in the file.
Experiment load_experiment_file(const std::string& path, Plugins& plugins);

// The TOML text of an experiment, which parse_experiment reads back to the
// same run: numbers in their shortest exact form, the settings not given
// written as comments with their defaults, and `plugins` = the plugin files
// loaded into `plugins`, by absolute path (none: no key).
std::string experiment_to_toml(const Experiment& experiment, const Plugins& plugins);

}  // namespace tvsolve
