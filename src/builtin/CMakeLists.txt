tvsolve_layer(tvsolve_builtin builtin)
target_link_libraries(tvsolve_builtin PUBLIC tvsolve_core tvsolve_dense tvsolve_sparse tvsolve_problems
                      tvsolve_sparse_problems tvsolve_robots)
if(TVSOLVE_HAVE_SUITESPARSE)
  target_link_libraries(tvsolve_builtin PUBLIC tvsolve_suitesparse)
  target_compile_definitions(tvsolve_builtin PRIVATE TVSOLVE_HAVE_SUITESPARSE)
endif()
if(TARGET tvsolve_ceres)
  target_link_libraries(tvsolve_builtin PUBLIC tvsolve_ceres)  # defines TVSOLVE_HAVE_CERES
endif()
if(TVSOLVE_HAVE_PETSC)
  target_link_libraries(tvsolve_builtin PUBLIC tvsolve_petsc)
  target_compile_definitions(tvsolve_builtin PRIVATE TVSOLVE_HAVE_PETSC)
endif()
if(TARGET tvsolve_urdf)
  target_link_libraries(tvsolve_builtin PUBLIC tvsolve_urdf)  # defines TVSOLVE_HAVE_URDF
endif()
target_sources(tvsolve_builtin PRIVATE builtin.cpp)
