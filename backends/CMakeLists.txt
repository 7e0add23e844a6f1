tvsolve_layer(tvsolve_dense dense)
target_link_libraries(tvsolve_dense PUBLIC tvsolve_core)
tvsolve_use_openmp(tvsolve_dense)  # the large normal equations (backends/dense/tile_threads.hpp)
add_subdirectory(dense)

# Sparse backends on Eigen alone (cg), and the base every sparse backend shares.
tvsolve_layer(tvsolve_sparse sparse)
target_link_libraries(tvsolve_sparse PUBLIC tvsolve_core)
tvsolve_use_openmp(tvsolve_sparse)
add_subdirectory(sparse)

# SPQR and CHOLMOD (GPL): built when SuiteSparse is found and wanted.
if(TVSOLVE_HAVE_SUITESPARSE)
  tvsolve_layer(tvsolve_suitesparse suitesparse)
  target_link_libraries(tvsolve_suitesparse PUBLIC tvsolve_sparse
                        PRIVATE SuiteSparse::SPQR SuiteSparse::CHOLMOD)
  tvsolve_use_openmp(tvsolve_suitesparse)
  add_subdirectory(suitesparse)
endif()

# PETSc and MPI (optional): the petsc backend and the distributed problems.
if(TVSOLVE_HAVE_PETSC)
  tvsolve_layer(tvsolve_petsc petsc)
  target_link_libraries(tvsolve_petsc PUBLIC tvsolve_core tvsolve_sparse_problems
                        PRIVATE PETSc::PETSc MPI::MPI_CXX)
  add_subdirectory(petsc)
endif()
