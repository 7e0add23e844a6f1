// The flags that describe one run: a --KEY for every field of the run's field list
// (run_description.hpp) and the plugins' settings, shared by the commands that make runs
// (`run`, `batch`, `tune`), so that they read alike and no field is mapped by hand here.
#pragma once

#include "plugin_flags.hpp"

#include "tvsolve/experiment.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace tvsolve::cli {

class RunFlags {
 public:
  PluginFlags settings;

  // Adds a flag for each description field (and each output field with `outputs`) to `cmd`,
  // but those in `skip` (fields a command sets its own way: a study's several steppers).
  // Add the plugin settings last, after the command's own options.
  void add_to(CLI::App& cmd, bool outputs = false, const std::set<std::string>& skip = {});
  // `base` with the flags of the fields given on `cmd` on top; the settings are not placed.
  Experiment resolve_fields(const CLI::App& cmd, Experiment base = {}) const;
  // `base` (a TOML file's run, or the defaults) with every flag given on `cmd` on top, the
  // settings placed with their plugins. Throws std::invalid_argument naming the flag.
  Experiment resolve(const Plugins& plugins, const CLI::App& cmd, Experiment base = {}) const;
  RunSpec resolve_spec(const Plugins& plugins, const CLI::App& cmd, RunSpec base = {}) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;  // field key → the texts given
  std::map<std::string, bool> flags_;                       // Flag fields
};

}  // namespace tvsolve::cli
