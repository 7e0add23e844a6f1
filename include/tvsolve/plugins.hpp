// A plugin set: the problems, steppers, backends and disturbance models a run
// can name. builtin_plugins() (tvsolve/builtin.hpp) is the default set; copy
// it, add your own, and pass the copy to whatever runs, so that a plugin you
// register reaches `run`, batches, studies, reproductions and tuning alike.
#pragma once

#include "tvsolve/disturbance.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/pseudo_inverse.hpp"
#include "tvsolve/registry.hpp"
#include "tvsolve/stepper.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace tvsolve {

// Makes a fresh backend each call (a run, or each thread of a batch, owns its own).
using BackendMaker = std::function<std::unique_ptr<PseudoInverse>()>;

using BackendRegistry = Registry<PseudoInverse>;
// A stepper that solves linear systems makes its backend with the maker.
using StepperRegistry = Registry<Stepper, const BackendMaker&>;
// A problem with an inner solve (the Stewart platform's forward kinematics)
// uses the run's backend through the maker; others ignore it.
using ProblemRegistry = Registry<Problem, const BackendMaker&>;
// A disturbance's settings are its positional parameters (constant:C is the
// setting "c"); the seed of random models comes beside them.
using DisturbanceRegistry = Registry<Disturbance, std::uint64_t>;

struct Plugins {
  ProblemRegistry problems{"problem"};
  StepperRegistry steppers{"stepper"};
  BackendRegistry backends{"backend"};
  DisturbanceRegistry disturbances{"noise"};
  // The pattern analyses of the sparse backends this set makes, shared by all
  // of them: the runs of a study and the threads of a batch analyze a common
  // pattern once. An analysis depends on the pattern alone, so no result
  // depends on what is cached; the least recently used of the few kept goes first.
  std::shared_ptr<AnalysisCache> analyses = std::make_shared<AnalysisCache>();
  // The plugin files loaded into this set, by canonical path (plugin_loader.hpp).
  std::vector<std::string> files;

  // A maker of backends `name` with `settings`, whose settings are checked
  // now (std::invalid_argument), not at the first call. The backends share
  // `analyses`.
  BackendMaker backend(const std::string& name, const Config& settings = {}) const;
  // Problem `name`; `inner` is the backend of an inner solve (none: the problem's own choice).
  std::unique_ptr<Problem> problem(const std::string& name, const Config& settings = {},
                                   const BackendMaker& inner = {}) const;
  // Stepper `name` with its gains, solving with backend `backend`.
  std::unique_ptr<Stepper> stepper(const std::string& name, const Config& gains = {},
                                   const std::string& backend = "cod",
                                   const Config& backend_settings = {}) const;
  // One spec, KIND[:V1,V2,…] (the values are the model's settings in order);
  // random terms take `seed`, offset by `index` so that two random terms of
  // one sum are independent.
  std::unique_ptr<Disturbance> disturbance(const std::string& spec, std::uint64_t seed,
                                           int index = 0) const;
  // The sum of several specs (none: zero).
  std::unique_ptr<Disturbance> disturbance_sum(const std::vector<std::string>& specs,
                                               std::uint64_t seed) const;
};

// Every setting key that the problems, steppers and backends of `plugins` declare, plain (`n`)
// and with its kind (`problem.n`), each with the plugins that declare it ("problem grid-linear"):
// what a front end makes a flag of.
std::map<std::string, std::set<std::string>> setting_keys(const Plugins& plugins);

// The core's own plugins: the five update rules and the disturbance models.
void register_core_steppers(StepperRegistry& registry);
void register_core_disturbances(DisturbanceRegistry& registry);

}  // namespace tvsolve
