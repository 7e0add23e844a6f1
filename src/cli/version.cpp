// `tvsolve --version`: the version and the optional parts this build compiled in.
#include "commands.hpp"

#include "tvsolve/version.hpp"

#include <sstream>

namespace tvsolve::cli {

std::string version_text() {
  std::ostringstream out;
  out << "tvsolve " << kVersion << "\n"
      << "libraries: " << (kSharedLibraries ? "shared" : "static") << "\n"
      << "options on: " << (*kFeaturesOn ? kFeaturesOn : "(none)") << "\n"
      << "options off: " << (*kFeaturesOff ? kFeaturesOff : "(none)");
  return out.str();
}

}  // namespace tvsolve::cli
