// The plugin: one registration, which `tvsolve --plugin FILE`, TVSOLVE_PLUGIN_PATH, an
// experiment file's `plugins = [...]` and Python's tvsolve.load_plugin run.
#include "breathing_sphere.hpp"

#include <tvsolve/plugin.hpp>

#include <memory>

TVSOLVE_PLUGIN(plugins) {
  plugins.problems.add(
      "breathing-sphere", "a sphere of breathing radius cut by a moving plane (2 x 3)",
      breathing::Options::settings().schema(),
      [](const tvsolve::Settings& settings, const tvsolve::BackendMaker&) {
        return std::make_unique<breathing::BreathingSphere>(
            breathing::Options::settings().read(settings));
      });
}
