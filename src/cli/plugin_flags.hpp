// The settings of plugins on the command line: `--set KEY=VALUE` (repeatable)
// and, for every key some registered plugin declares, `--KEY VALUE` — made
// from the schemas, so that no stepper name or gain is written in the CLI.
// A key given twice, in either form, is an error.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/simulate.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

namespace tvsolve::cli {

class PluginFlags {
 public:
  // Adds --set and the --KEY flags that do not clash with `cmd`'s own options.
  void add_to(CLI::App& cmd, const Plugins& plugins);
  // KEY → VALUE from both forms; throws std::invalid_argument on a malformed
  // --set or a key given twice.
  Config collect() const;

 private:
  std::vector<std::string> set_;
  std::map<std::string, std::vector<std::string>> flags_;  // key → the values given
};

// "T0,T1" → a window; throws std::invalid_argument naming --window.
Window parse_window(const std::string& text);

// Validators for options bound to numbers, so that the flag's text is judged
// by the library's strict parsers (config.hpp) before CLI11 converts it:
// "1e400" is "too large for a double", not inf; "-1" is no seed.
CLI::Validator finite_number();
CLI::Validator unsigned_integer();

}  // namespace tvsolve::cli
