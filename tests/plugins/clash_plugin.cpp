// A plugin that adds a problem of its own, then one named as a built-in: refused whole, so
// that its first problem is not left behind either.
#include "tvsolve/plugin.hpp"

#include <memory>

TVSOLVE_PLUGIN(plugins) {
  const auto none = [](const tvsolve::Settings&, const tvsolve::BackendMaker&)
      -> std::unique_ptr<tvsolve::Problem> { return nullptr; };
  plugins.problems.add("clash-first", "added before the clash", tvsolve::Schema(), none);
  plugins.problems.add("paper-linear", "a built-in's name", tvsolve::Schema(), none);
}
