# Steppers built on external solvers. tvsolve_ceres: the `ceres` solve-to-convergence stepper and
# the autodiff problems of include/tvsolve/autodiff.hpp (Ceres' Jets).
if(TVSOLVE_WITH_CERES)
  add_subdirectory(ceres)
endif()
