tvsolve_layer(tvsolve_experiments experiments)
target_link_libraries(tvsolve_experiments PUBLIC tvsolve_builtin tvsolve_report)
target_sources(tvsolve_experiments PRIVATE batch.cpp study.cpp)
if(OpenMP_CXX_FOUND)
  target_link_libraries(tvsolve_experiments PRIVATE OpenMP::OpenMP_CXX)  # batch runs
endif()
