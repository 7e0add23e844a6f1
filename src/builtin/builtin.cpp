#include "tvsolve/builtin.hpp"

#include "tvsolve/backends/dense.hpp"
#include "tvsolve/problems/registration.hpp"
#ifdef TVSOLVE_HAVE_CERES
#include "tvsolve/solvers/ceres.hpp"
#endif

#include <stdexcept>

namespace tvsolve {

const Plugins& builtin_plugins() {
  static const Plugins plugins = [] {
    Plugins p;
    register_core_steppers(p.steppers);
    register_core_disturbances(p.disturbances);
    register_dense_backends(p.backends);
    register_linear_problems(p.problems);
    register_robot_problems(p.problems);
#ifdef TVSOLVE_HAVE_CERES
    register_ceres_steppers(p.steppers);
#else
    // Named, so that asking for it says why it is absent instead of "unknown stepper".
    p.steppers.add("ceres", "not compiled in (needs Ceres: libceres-dev)", Schema(),
                   [](const Settings&, const BackendMaker&) -> std::unique_ptr<Stepper> {
                     throw std::invalid_argument(
                         "stepper 'ceres' is not compiled in: install libceres-dev and "
                         "configure with -DTVSOLVE_WITH_CERES=ON");
                   });
#endif
    return p;
  }();
  return plugins;
}

}  // namespace tvsolve
