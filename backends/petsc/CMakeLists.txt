target_sources(tvsolve_petsc PRIVATE
  distributed_bratu.cpp
  distributed_grid_linear.cpp
  own_options.cpp
  petsc_backend.cpp
  petsc_runtime.cpp
  projected_guess.cpp
  register.cpp
  row_block.cpp)
