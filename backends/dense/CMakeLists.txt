target_sources(tvsolve_dense PRIVATE
  cod.cpp
  svd.cpp
  normal_equations.cpp
  normal_cholesky.cpp
  damped.cpp
  register.cpp)
