# The experiments: each reproduction and study in its folder, as compute.cpp
# (options → results), assess.cpp (results → claims) and render.cpp (→ report);
# gain tuning beside them.
tvsolve_layer(tvsolve_experiments experiments)
target_link_libraries(tvsolve_experiments PUBLIC tvsolve_report tvsolve_robots)
foreach(experiment table1 puma560 panda_clover serial_butterfly stewart study zoo)
  target_sources(tvsolve_experiments PRIVATE
    ${experiment}/compute.cpp ${experiment}/assess.cpp ${experiment}/render.cpp)
endforeach()
target_sources(tvsolve_experiments PRIVATE
  common/baseline.cpp common/claims.cpp common/conventions.cpp common/method.cpp common/reporting.cpp common/tracking.cpp
  table1/baseline.cpp puma560/baseline.cpp zoo/table.cpp study/settings.cpp study/sweeps.cpp tune.cpp tune_objective.cpp tune_region.cpp tune_settings.cpp
  batch.cpp batch_job.cpp batch_ranks.cpp batch_shards.cpp reproductions.cpp reproduction_data.cpp tune_report.cpp)
# Gain tuning runs NLopt; without it tune() says it is not compiled in.
if(TVSOLVE_WITH_NLOPT)
  target_link_libraries(tvsolve_experiments PRIVATE NLopt::nlopt)
  target_compile_definitions(tvsolve_experiments PRIVATE TVSOLVE_HAVE_NLOPT)
endif()
# The `ceres` row of Table I and PUMA 560 (common/baseline.cpp), where the stepper is built in.
if(TVSOLVE_WITH_CERES)
  target_compile_definitions(tvsolve_experiments PRIVATE TVSOLVE_HAVE_CERES)
endif()
tvsolve_use_openmp(tvsolve_experiments)  # batch runs
