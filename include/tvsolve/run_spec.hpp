// One run described by names and values — what `tvsolve run`'s flags, a TOML
// experiment file and the Python `tvsolve.run(...)` all fill — and the
// function that checks it whole, builds its pieces from a plugin set, and
// runs it.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/simulate.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve {

struct RunSpec {
  std::string problem = "paper-linear";
  Config problem_settings;  // checked against the problem's schema
  std::string stepper = "mni";
  Config gains;             // checked against the stepper's schema
  std::string backend = "cod";
  Config backend_settings;  // checked against the backend's schema
  std::vector<std::string> noise;  // disturbance specs, summed (none: zero)
  std::uint64_t seed = 1;          // of the random noise
  SimulateOptions options;         // Δ, span, window, injection
  std::vector<double> x0;          // empty: the problem's default initial state
  // The plugin files (plugin_loader.hpp) the set that made the run had loaded, by canonical
  // path: what a checkpoint's resume, a JSON summary's reader or a regenerating command line
  // loads again. Front ends fill it from their set (Plugins::files); none: the built-ins alone.
  std::vector<std::string> plugins;
};

// Where each key of a flat settings map belongs: `problem.n`, `stepper.theta` and
// `backend.tolerance` to the plugin they name; a short key `n` to the one of the problem, the
// stepper and the backend of `spec` whose schema declares it. Throws std::invalid_argument,
// naming the key and the plugins, for a key none declares (with the nearest key any of them
// declares), a short key several declare (naming each long form), and a key given twice.
void assign_settings(const Plugins& plugins, RunSpec& spec, const Config& flat);
// "problem 'grid-linear'", … for each plugin of `spec` that declares the setting `key`.
std::vector<std::string> settings_owners(const Plugins& plugins, const RunSpec& spec,
                                         const std::string& key);

// The pieces of a run, made and checked before any sample.
struct RunParts {
  std::unique_ptr<Problem> problem;
  std::unique_ptr<Stepper> stepper;
  std::unique_ptr<Disturbance> disturbance;
  Eigen::VectorXd x0;
};
// Throws std::invalid_argument with one line naming what is wrong.
RunParts make_run(const Plugins& plugins, const RunSpec& spec);

// make_run, then simulate at position level.
Result run(const Plugins& plugins, const RunSpec& spec, const std::vector<Observer*>& observers = {});

}  // namespace tvsolve
