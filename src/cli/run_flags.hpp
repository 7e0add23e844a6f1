// The flags that describe one run — problem, stepper, backend, Δ, span, x0,
// noise, injection, seed, window and the plugins' settings — shared by the
// commands that make runs (`run`, `tune`), so that they read alike.
#pragma once

#include "plugin_flags.hpp"

#include "tvsolve/run_spec.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace tvsolve::cli {

struct RunFlags {
  RunSpec spec;  // filled by CLI11 where a flag maps onto it directly
  std::string x0, window, injection = "scaled";
  PluginFlags settings;

  // Adds the run's flags to `cmd`. Add the plugin settings last, after the
  // command's own options (settings.add_to skips a --KEY that clashes).
  void add_to(CLI::App& cmd);
  // `base` (a TOML file's run, or the defaults) with every flag given on `cmd`
  // on top: texts parsed, settings placed with their plugins. Throws
  // std::invalid_argument naming the flag.
  RunSpec resolve(const Plugins& plugins, const CLI::App& cmd, RunSpec base = {}) const;
};

}  // namespace tvsolve::cli
