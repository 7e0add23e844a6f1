// The text of `tvsolve list`: every plugin of a set, by kind, with its
// declared settings and rules. A function of the Plugins, so that a test can
// list a set of its own (tests/test_settings_once.cpp).
#pragma once

#include "tvsolve/plugins.hpp"

#include <string>

namespace tvsolve::cli {

std::string list_text(const Plugins& plugins);

}  // namespace tvsolve::cli
