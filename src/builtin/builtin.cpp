#include "tvsolve/builtin.hpp"

#include "tvsolve/backends/dense.hpp"
#include "tvsolve/problems/registration.hpp"

namespace tvsolve {

const Plugins& builtin_plugins() {
  static const Plugins plugins = [] {
    Plugins p;
    register_core_steppers(p.steppers);
    register_core_disturbances(p.disturbances);
    register_dense_backends(p.backends);
    register_linear_problems(p.problems);
    register_robot_problems(p.problems);
    return p;
  }();
  return plugins;
}

}  // namespace tvsolve
