target_sources(tvsolve_sparse_problems PRIVATE
  bratu.cpp
  bratu_classic.cpp
  grid_linear.cpp
  register.cpp)
