tvsolve_layer(tvsolve_ceres ceres)
# PUBLIC: include/tvsolve/autodiff.hpp includes Ceres' jet.h; the guard tells builtin_plugins()
# and the tests that the layer is there.
target_link_libraries(tvsolve_ceres PUBLIC tvsolve_core Ceres::ceres)
target_compile_definitions(tvsolve_ceres PUBLIC TVSOLVE_HAVE_CERES)
target_sources(tvsolve_ceres PRIVATE
  sample_model.cpp
  ceres_stepper.cpp
  register.cpp)
