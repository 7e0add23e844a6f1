tvsolve_layer(tvsolve_builtin builtin)
target_link_libraries(tvsolve_builtin PUBLIC tvsolve_core tvsolve_dense tvsolve_problems tvsolve_robots)
if(TARGET tvsolve_ceres)
  target_link_libraries(tvsolve_builtin PUBLIC tvsolve_ceres)  # defines TVSOLVE_HAVE_CERES
endif()
target_sources(tvsolve_builtin PRIVATE builtin.cpp)
