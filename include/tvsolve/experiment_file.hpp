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

#include <functional>
#include <string>

namespace tvsolve {

// Reads an experiment from TOML text; `source` names it in errors. Unset keys
// keep RunSpec's defaults. The names are looked up and each table is checked
// against its plugin's schema in `plugins`. Throws std::invalid_argument with
// one line "SOURCE:LINE:COLUMN: what is wrong" — an unknown key names the
// nearest valid one. A codec: the rules across values are parse_experiment_run's.
Experiment parse_experiment(const std::string& text, const std::string& source,
                            const Plugins& plugins);
// What completes a file's run before the rules across its values are checked: a command
// line's flags over it (`tvsolve run e.toml --tf 30`). Identity when empty.
using ExperimentCompletion = std::function<Experiment(Experiment)>;

// parse_experiment, then the run `complete` makes of it checked as a whole (tf > t0, a window
// inside the run, x0's length), each rule placed at the file's value whose leaving out
// satisfies it, or at no place when the completion alone breaks it.
Experiment parse_experiment_run(const std::string& text, const std::string& source,
                                const Plugins& plugins, const ExperimentCompletion& complete = {});
// parse_experiment of a file; also throws std::invalid_argument when it cannot be read. The
// files of its `plugins = [...]` (paths relative to the file's folder) must be loaded into
// `plugins` already (plugin_loader.hpp); an unloaded one is an error naming it.
Experiment read_experiment_file(const std::string& path, const Plugins& plugins);
// What `tvsolve run FILE` reads: the files of its `plugins = [...]` loaded into `plugins` (a
// refused plugin is an error at its place in the file), then the file read and its run checked
// as parse_experiment_run's.
Experiment load_experiment_file(const std::string& path, Plugins& plugins,
                                const ExperimentCompletion& complete = {});

// The TOML text of an experiment, which parse_experiment reads back to the
// same run: numbers in their shortest exact form, the settings not given
// written as comments with their defaults, and `plugins` = the plugin files
// loaded into `plugins`, by absolute path (none: no key).
std::string experiment_to_toml(const Experiment& experiment, const Plugins& plugins);

}  // namespace tvsolve
