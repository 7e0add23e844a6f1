// The flags that describe one run — `tvsolve run`'s — shared with the
// commands that make many runs of it (`tvsolve batch`).
#pragma once

#include "plugin_flags.hpp"

#include "tvsolve/run_spec.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace tvsolve::cli {

struct RunFlags {
  RunSpec spec;
  std::string x0, window, injection = "scaled";
  PluginFlags settings;
};

// --problem, --stepper, --backend, --dt, --t0, --tf, --x0, --noise,
// --injection, --seed, --window. The plugin settings (--set, --KEY) are added
// by flags.settings.add_to(), after the command's own flags.
void add_run_flags(CLI::App& cmd, RunFlags& flags);

// The spec's options from the text flags (injection, window, x0); throws
// std::invalid_argument naming the flag. Plugin settings are not assigned.
void read_run_flags(RunFlags& flags);

}  // namespace tvsolve::cli
