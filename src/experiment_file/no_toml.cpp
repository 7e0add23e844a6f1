// The experiment file functions of a build without toml++: each says so, one line.
#include "tvsolve/experiment_file.hpp"

#include <stdexcept>

namespace tvsolve {
namespace {

[[noreturn]] void no_toml() {
  throw std::invalid_argument(
      "this tvsolve was built without TOML support (install libtomlplusplus-dev and rebuild)");
}

}  // namespace

Experiment parse_experiment(const std::string&, const std::string&, const Plugins&) { no_toml(); }
Experiment parse_experiment_run(const std::string&, const std::string&, const Plugins&,
                                const ExperimentCompletion&) {
  no_toml();
}
Experiment read_experiment_file(const std::string&, const Plugins&) { no_toml(); }
Experiment load_experiment_file(const std::string&, Plugins&, const ExperimentCompletion&) {
  no_toml();
}
std::string experiment_to_toml(const Experiment&, const Plugins&) { no_toml(); }

}  // namespace tvsolve
