target_sources(tvsolve_problems PRIVATE
  lyapunov.cpp
  matrix_inverse.cpp
  pseudo_inverse.cpp
  register.cpp
  rotation.cpp
  sylvester.cpp)
