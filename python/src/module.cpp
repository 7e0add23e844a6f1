// `import tvsolve`: the library from Python (docs/python.md).
#include "bindings.hpp"

#include "tvsolve/version.hpp"

#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> words(const char* text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

PYBIND11_MODULE(_tvsolve, m) {
  m.doc() = "tvsolve: Newton-type solvers for time-varying equations f(x, t) = 0 under noise";
  m.attr("__version__") = tvsolve::kVersion;
  m.attr("features") = words(tvsolve::build_info().features_on);
  m.attr("shared_libraries") = tvsolve::build_info().shared_libraries;
  tvsolve::python::bind_plugins(m);
  tvsolve::python::bind_run(m);
  tvsolve::python::bind_experiments(m);
  tvsolve::python::bind_reproductions(m);
  tvsolve::python::bind_urdf(m);
}
