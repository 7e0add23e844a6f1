// Loading plugins (shared libraries written with plugin.hpp) into a plugin
// set: what `tvsolve --plugin`, TVSOLVE_PLUGIN_PATH, an experiment file's
// `plugins = [...]` and Python's tvsolve.load_plugin call.
//
// The program that loads a plugin must hold tvsolve's code once, for the
// plugin to use: a program linked to the shared libraries does; one linked to
// the static ones exports its symbols and holds every layer whole
// (tvsolve_plugin_host in CMake: docs/architecture.md, "Plugins as files").
// A plugin is never unloaded: what it registered runs its code.
#pragma once

#include "tvsolve/plugins.hpp"

#include <string>
#include <vector>

namespace tvsolve {

// Loads the plugin file at `path` (relative to the working directory) into
// `plugins`. Its stamp is checked before any of its code runs; it registers
// into a copy of the set, which replaces `plugins` only when the whole
// registration succeeded. The same file (by its canonical path) loaded again
// into one set is loaded once. Throws std::invalid_argument, one line naming
// the file: no such file, not a shared library, no TVSOLVE_PLUGIN in it,
// built against another tvsolve version or C++ ABI (naming both), or an entry
// whose name the set has already (a built-in's or an earlier plugin's).
void load_plugin(Plugins& plugins, const std::string& path);

// The files of a TVSOLVE_PLUGIN_PATH value: colon-separated, empty ones skipped.
std::vector<std::string> plugin_path_files(const std::string& value);
// Those of the environment's TVSOLVE_PLUGIN_PATH (none when it is unset).
std::vector<std::string> environment_plugin_files();

// The values of `--plugin PATH` and `--plugin=PATH` among the program's
// arguments before its subcommand (the first argument that is not an option):
// a program loads them before it makes the flags of the plugins' settings.
// Before the command or after it (`tvsolve run --plugin PATH`, as command_line_of writes them).
std::vector<std::string> plugin_arguments(int argc, const char* const* argv);
// Loads each file of `files` (a run's RunSpec::plugins: a checkpoint's, a summary's) that
// `plugins` has not loaded yet; load_plugin's errors.
void load_missing_plugins(Plugins& plugins, const std::vector<std::string>& files);

}  // namespace tvsolve
