// A plugin of this version whose types were laid out otherwise (headers of another commit, or
// another C++ ABI): the layout stamp differs.
#include "tvsolve/plugin.hpp"

TVSOLVE_PLUGIN_EXPORT const char tvsolve_plugin_version[] = TVSOLVE_VERSION_STRING;
TVSOLVE_PLUGIN_EXPORT const unsigned long tvsolve_plugin_layout = tvsolve::plugin_layout() + 1;
TVSOLVE_PLUGIN_EXPORT void tvsolve_plugin_register(tvsolve::Plugins&) {}
