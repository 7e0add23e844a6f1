#include "experiment_files.hpp"

#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"
#endif

#include <stdexcept>

namespace tvsolve::cli {
namespace {

#ifndef TVSOLVE_HAVE_TOML
[[noreturn]] void no_toml() {
  throw std::invalid_argument(
      "this tvsolve was built without TOML support (install libtomlplusplus-dev and rebuild)");
}
#endif

}  // namespace

Experiment load_experiment(const std::string& path, const Plugins& plugins) {
#ifdef TVSOLVE_HAVE_TOML
  return read_experiment_file(path, plugins);
#else
  (void)path, (void)plugins;
  no_toml();
#endif
}

std::string experiment_toml(const Experiment& experiment, const Plugins& plugins) {
#ifdef TVSOLVE_HAVE_TOML
  return experiment_to_toml(experiment, plugins);
#else
  (void)experiment, (void)plugins;
  no_toml();
#endif
}

}  // namespace tvsolve::cli
