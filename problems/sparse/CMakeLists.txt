target_sources(tvsolve_sparse_problems PRIVATE
  bratu.cpp
  grid_linear.cpp
  register.cpp)
