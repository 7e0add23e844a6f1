// A plugin as another tvsolve version would have built it: the stamp by hand, with version
// 0.0.1 (TVSOLVE_PLUGIN writes the version of the headers it is compiled with).
#include "tvsolve/plugin.hpp"

TVSOLVE_PLUGIN_EXPORT const char tvsolve_plugin_version[] = "0.0.1";
TVSOLVE_PLUGIN_EXPORT const unsigned long tvsolve_plugin_layout = tvsolve::plugin_layout();
TVSOLVE_PLUGIN_EXPORT void tvsolve_plugin_register(tvsolve::Plugins& plugins) {
  plugins.problems.add("other-version-problem", "never registered", tvsolve::Schema(),
                       [](const tvsolve::Settings&, const tvsolve::BackendMaker&)
                           -> std::unique_ptr<tvsolve::Problem> { return nullptr; });
}
