// What every reproduction lets its caller choose: the rules of its rows (each
// a plugin by name, so that a stepper a user registers can take a row), the
// backend and the seed of the random noise. The defaults are the papers'.
#pragma once

#include "tvsolve/config.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/simulate.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tvsolve::experiments {

// A row of a reproduction: a rule as the paper names it, and the plugin that runs it.
struct Method {
  std::string
      label;  // the paper's name ("MNI", "DTNSNP"); the assessment finds the paper's rules by it
  std::string stepper;       // the stepper's registry name
  Config settings = {};      // the stepper's own settings; they win over the experiment's gains
  std::string backend = {};  // empty: the experiment's backend
};

struct ReproductionOptions {
  std::string backend = "cod";
  Config backend_settings;
  std::uint64_t seed = 1;  // of the random noise
  // How the noise of the reproduction's runs enters the update (docs/noise.md); a diagnostic
  // run that names its own convention (the raw rows of seed 001's reproductions) keeps it.
  NoiseInjection injection = NoiseInjection::ScaledBySamplingPeriod;
};

// The index of the method labelled `label`; throws std::invalid_argument
// naming `experiment`, the label and the labels there are.
std::size_t method_index(const std::vector<Method>& methods, const std::string& label,
                         const std::string& experiment);

// The stepper of `method`: those of `gains` that its schema declares, then
// method.settings, solving with method.backend (or options.backend).
std::unique_ptr<Stepper> make_stepper(const Plugins& plugins, const Method& method,
                                      const Config& gains, const ReproductionOptions& options);

}  // namespace tvsolve::experiments
