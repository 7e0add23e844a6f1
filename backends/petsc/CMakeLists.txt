target_sources(tvsolve_petsc PRIVATE
  distributed_bratu.cpp
  distributed_grid_linear.cpp
  petsc_backend.cpp
  petsc_runtime.cpp
  register.cpp
  row_block.cpp)
