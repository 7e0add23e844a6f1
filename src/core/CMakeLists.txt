tvsolve_layer(tvsolve_core core)
target_link_libraries(tvsolve_core PUBLIC Eigen3::Eigen)
# dlopen, for the plugin files (plugin_loader.cpp).
target_link_libraries(tvsolve_core PRIVATE ${CMAKE_DL_LIBS})
# The sparse products run over rows or columns in parallel.
tvsolve_use_openmp(tvsolve_core)
target_sources(tvsolve_core PRIVATE
  c_locale.cpp
  checkpoint.cpp
  config.cpp
  exit_codes.cpp
  disturbance.cpp
  fold_watch.cpp
  input_file.cpp
  linear_problem.cpp
  plugin_loader.cpp
  plugins.cpp
  problem.cpp
  run_checks.cpp
  run_description.cpp
  run_spec.cpp
  printable.cpp
  pseudo_inverse.cpp
  schema.cpp
  simulate.cpp
  solve_history.cpp
  sparse_linear_problem.cpp
  sparse_pattern.cpp
  sparse_products.cpp
  stepper.cpp
  steppers/common_form.cpp
  steppers/nri.cpp
  steppers/znn.cpp
  steppers/zdt.cpp
  steppers/integral.cpp
  steppers/register.cpp
  work_budget.cpp)
