target_sources(tvsolve_sparse_problems PRIVATE
  bratu.cpp
  bratu_classic.cpp
  five_point_grid.cpp
  grid_linear.cpp
  register.cpp)
