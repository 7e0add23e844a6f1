// Writing a plugin: a shared library that adds problems, steppers, backends and
// noise models to the plugin set a program runs with. Its one source file with
// a registration says
//
//     #include <tvsolve/plugin.hpp>
//     TVSOLVE_PLUGIN(plugins) { plugins.problems.add("mine", …); }
//
// and it is built as a MODULE library linked to tvsolve::plugin
// (examples/plugin, docs/extending.md). `tvsolve --plugin FILE`, the
// TVSOLVE_PLUGIN_PATH variable, `plugins = [...]` in an experiment file and
// Python's tvsolve.load_plugin load it (plugin_loader.hpp).
#pragma once

#include "tvsolve/plugins.hpp"
#include "tvsolve/version.hpp"

namespace tvsolve {

// What must agree between a plugin and the program besides the version: the
// C++ ABI and the sizes of the types they hand each other. A plugin built by
// another compiler ABI, or against headers whose types changed within one
// version (a development tree), is refused instead of crashing.
constexpr unsigned long plugin_layout() {
  unsigned long h = 1469598103UL;
  for (unsigned long part :
       {static_cast<unsigned long>(sizeof(Plugins)), static_cast<unsigned long>(sizeof(Schema)),
        static_cast<unsigned long>(sizeof(Settings)), static_cast<unsigned long>(sizeof(Config)),
        static_cast<unsigned long>(sizeof(Evaluation)),
        static_cast<unsigned long>(sizeof(ProblemRegistry)),
#ifdef __GXX_ABI_VERSION
        static_cast<unsigned long>(__GXX_ABI_VERSION),
#endif
#ifdef _GLIBCXX_USE_CXX11_ABI
        static_cast<unsigned long>(_GLIBCXX_USE_CXX11_ABI) + 7UL,
#endif
        static_cast<unsigned long>(sizeof(std::string))})
    h = (h ^ part) * 16777619UL;
  return h;
}

}  // namespace tvsolve

// The stamp and the registration a plugin exports, under C names that stay the
// same in every version, so that the loader reads a plugin's version before
// it runs any of the plugin's code:
//   tvsolve_plugin_version  the TVSOLVE_VERSION_STRING it was built against
//   tvsolve_plugin_layout   its tvsolve::plugin_layout()
//   tvsolve_plugin_register adds its entries to the set it is given
#define TVSOLVE_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
#define TVSOLVE_PLUGIN(PLUGINS)                                                              \
  TVSOLVE_PLUGIN_EXPORT const char tvsolve_plugin_version[] = TVSOLVE_VERSION_STRING;        \
  TVSOLVE_PLUGIN_EXPORT const unsigned long tvsolve_plugin_layout = tvsolve::plugin_layout(); \
  TVSOLVE_PLUGIN_EXPORT void tvsolve_plugin_register(tvsolve::Plugins& PLUGINS)
