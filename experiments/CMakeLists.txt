tvsolve_layer(tvsolve_experiments experiments)
target_link_libraries(tvsolve_experiments PUBLIC tvsolve_builtin tvsolve_report)
target_sources(tvsolve_experiments PRIVATE study.cpp tune.cpp tune_objective.cpp tune_region.cpp)
# Gain tuning runs NLopt; without it tune() says it is not compiled in.
if(TVSOLVE_WITH_NLOPT)
  target_link_libraries(tvsolve_experiments PRIVATE NLopt::nlopt)
  target_compile_definitions(tvsolve_experiments PRIVATE TVSOLVE_HAVE_NLOPT)
endif()
