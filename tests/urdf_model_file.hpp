// The shipped URDF models (models/NAME.urdf) by name, for the URDF tests.
#pragma once

#include <string>

namespace tvsolve_test {

inline std::string model_file(const std::string& name) {
  return std::string(TVSOLVE_SOURCE_DIR) + "/models/" + name + ".urdf";
}

}  // namespace tvsolve_test
