#include "tvsolve/builtin.hpp"

#include "tvsolve/backends/dense.hpp"
#include "tvsolve/backends/sparse.hpp"
#include "tvsolve/plugin_loader.hpp"
#include "tvsolve/problems/registration.hpp"
#include "tvsolve/problems/sparse.hpp"
#ifdef TVSOLVE_HAVE_SUITESPARSE
#include "tvsolve/backends/suitesparse.hpp"
#endif
#ifdef TVSOLVE_HAVE_CERES
#include "tvsolve/solvers/ceres.hpp"
#endif
#ifdef TVSOLVE_HAVE_PETSC
#include "tvsolve/backends/petsc.hpp"
#endif
#ifdef TVSOLVE_HAVE_URDF
#include "tvsolve/problems/urdf.hpp"
#endif

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tvsolve {

const Plugins& builtin_plugins() {
  static const Plugins plugins = [] {
    Plugins p;
    register_core_steppers(p.steppers);
    register_core_disturbances(p.disturbances);
    register_dense_backends(p.backends);
#ifdef TVSOLVE_HAVE_SUITESPARSE
    register_suitesparse_backends(p.backends);
    register_sparse_backends(p.backends, make_cholmod_normal_factor);
#else
    const std::string why =
        "tvsolve was built without SuiteSparse (TVSOLVE_WITH_SUITESPARSE=OFF, or SuiteSparse "
        "not found); the sparse backend cg, and the dense backends on small sparse J, remain";
    p.backends.add_absent("spqr", why).add_absent("cholmod", why);
    register_sparse_backends(p.backends, {});
#endif
    register_linear_problems(p.problems);
#ifdef TVSOLVE_HAVE_PETSC
    register_petsc_backends(p.backends);
    // Under mpirun with several ranks, grid-linear and bratu are spread over them.
    DistributedMakers spread;
    spread.grid_linear = [](const GridLinearOptions& o) -> std::unique_ptr<Problem> {
      return mpi_processes().size > 1 ? make_distributed_grid_linear(o) : nullptr;
    };
    spread.bratu = [](const BratuOptions& o) -> std::unique_ptr<Problem> {
      return mpi_processes().size > 1 ? make_distributed_bratu(o) : nullptr;
    };
    register_sparse_problems(p.problems, spread);
#else
    p.backends.add_absent("petsc", "tvsolve was built without PETSc (TVSOLVE_WITH_PETSC=OFF, or "
                                   "PETSc/MPI not found: libpetsc-real-dev, libopenmpi-dev)");
    register_sparse_problems(p.problems);
#endif
    register_robot_problems(p.problems);
#ifdef TVSOLVE_HAVE_URDF
    register_urdf_problems(p.problems);
#else
    p.problems.add_absent("urdf-tracking", "tvsolve was built without urdfdom (install "
                                           "liburdfdom-dev, configure with TVSOLVE_WITH_URDF=ON)");
#endif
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

Plugins program_plugins(const std::vector<std::string>& files) {
  Plugins plugins = builtin_plugins();
  for (const std::string& file : environment_plugin_files()) {
    try {
      load_plugin(plugins, file);
    } catch (const std::invalid_argument& e) {  // say where the name came from
      throw std::invalid_argument(std::string("TVSOLVE_PLUGIN_PATH: ") + e.what());
    }
  }
  for (const std::string& file : files) load_plugin(plugins, file);
  return plugins;
}

ProcessGroup run_processes() {
#ifdef TVSOLVE_HAVE_PETSC
  return mpi_processes();
#else
  return {};
#endif
}

bool error_printed_by_rank_zero() {
  const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
  const char* programs = std::getenv("OMPI_NUM_APP_CTX");
  return rank && programs && std::string(rank) != "0" && std::string(programs) == "1";
}

void abort_run_processes([[maybe_unused]] int code) {
#ifdef TVSOLVE_HAVE_PETSC
  abort_mpi_processes(code);
#endif
}

}  // namespace tvsolve
