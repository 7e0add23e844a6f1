// The built-in plugin set: the core's rules and disturbance models, the dense
// backends, the linear problems and the robots. Made once, on first use, and
// read-only afterwards; copy it to add plugins of your own (plugins.hpp).
#pragma once

#include "tvsolve/plugins.hpp"

namespace tvsolve {

const Plugins& builtin_plugins();

}  // namespace tvsolve
