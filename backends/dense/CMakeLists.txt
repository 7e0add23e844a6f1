target_sources(tvsolve_dense PRIVATE
  cod.cpp
  svd.cpp
  normal_cholesky.cpp
  damped.cpp
  register.cpp)
