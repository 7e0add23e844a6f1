// The text of a plugin set: every plugin by kind, with its description, its declared settings
// (type, range, default, help) and its rules — what `tvsolve list` prints, a function of the
// Plugins so that any set (a user's, a test's) can be listed.
#pragma once

#include "tvsolve/plugins.hpp"

#include <string>

namespace tvsolve::report {

// The heading of each kind's section: a front end says there how its users name a plugin and
// give its settings.
struct PluginListHeadings {
  std::string problems = "problems", steppers = "steppers", backends = "backends",
              disturbances = "noise models";
};

std::string plugin_list_text(const Plugins& plugins, const PluginListHeadings& headings = {});

}  // namespace tvsolve::report
