// The settings of plugins on the command line: `--set KEY=VALUE` (repeatable) and a flag for
// every key some registered plugin declares — `--problem.KEY`, `--stepper.KEY`, `--backend.KEY`
// always, and the short `--KEY` where no option of the command has that name — made from the
// schemas, so that no stepper name or gain is written in the CLI. A key given twice, in any
// form, is an error; so is a command option whose name the run's plugins also declare as a
// setting (`tune --history` with a backend that has a `history`): both are named.
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/run_spec.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tvsolve::cli {

class PluginFlags {
 public:
  void add_to(CLI::App& cmd, const Plugins& plugins);
  // KEY → VALUE from every form, KEY as given (`n` or `problem.n`); throws
  // std::invalid_argument on a malformed --set or a key given twice.
  Config collect() const;
  // Throws std::invalid_argument when an option of the command given on `cmd` has the name of a
  // setting of `spec`'s plugins that no other form gives, naming both and the long form to
  // write instead (with `--set seed=1` beside it, `--seed` can only be the option).
  void check_clashes(const CLI::App& cmd, const Plugins& plugins, const RunSpec& spec) const;

 private:
  std::vector<std::string> set_;
  std::map<std::string, std::vector<std::string>> flags_;  // key → the values given
  std::set<std::string> clashes_;  // keys that are also options of the command
};

// Validators for options bound to numbers, so that the flag's text is judged
// by the library's strict parsers (config.hpp) before CLI11 converts it:
// "1e400" is "too large for a double", not inf; "-1" is no seed; a count beyond
// what holds it (99999999999999999999 samples) is refused, not clamped.
CLI::Validator finite_number();
CLI::Validator count_number(std::uint64_t most = std::numeric_limits<std::uint64_t>::max());
// The validator for an option bound to the integer `T` (long, int): at most its largest.
template <typename T>
CLI::Validator count_of() {
  return count_number(static_cast<std::uint64_t>(std::numeric_limits<T>::max()));
}

}  // namespace tvsolve::cli
