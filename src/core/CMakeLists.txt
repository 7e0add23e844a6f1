target_sources(tvsolve PRIVATE
  builtin.cpp
  config.cpp
  csv_trace.cpp
  disturbance.cpp
  linear_problem.cpp
  problem.cpp
  pseudo_inverse.cpp
  simulate.cpp
  study.cpp
  stepper.cpp
  steppers/nri.cpp
  steppers/znn.cpp
  steppers/zdt.cpp
  steppers/integral.cpp
  steppers/register.cpp)
