target_sources(tvsolve_sparse PRIVATE
  cg.cpp
  register.cpp
  sparse_backend.cpp)
