target_sources(tvsolve PRIVATE
  cod.cpp
  svd.cpp
  normal_cholesky.cpp
  damped.cpp
  register.cpp)
