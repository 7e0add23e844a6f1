tvsolve_layer(tvsolve_core core)
target_link_libraries(tvsolve_core PUBLIC Eigen3::Eigen)
target_sources(tvsolve_core PRIVATE
  checkpoint.cpp
  config.cpp
  disturbance.cpp
  linear_problem.cpp
  plugins.cpp
  problem.cpp
  run_spec.cpp
  pseudo_inverse.cpp
  schema.cpp
  simulate.cpp
  steppers/common_form.cpp
  steppers/nri.cpp
  steppers/znn.cpp
  steppers/zdt.cpp
  steppers/integral.cpp
  steppers/register.cpp
  work_budget.cpp)
