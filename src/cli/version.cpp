// `tvsolve --version`: the version and the optional parts this build compiled in.
#include "commands.hpp"

#include "tvsolve/version.hpp"

#include <sstream>

namespace tvsolve::cli {

std::string version_text() {
  const BuildInfo build = build_info();
  std::ostringstream out;
  out << "tvsolve " << kVersion << "\n"
      << "libraries: " << (build.shared_libraries ? "shared" : "static") << "\n"
      << "options on: " << (*build.features_on ? build.features_on : "(none)") << "\n"
      << "options off: " << (*build.features_off ? build.features_off : "(none)");
  return out.str();
}

}  // namespace tvsolve::cli
