# The experiments: each reproduction and study in its folder, as compute.cpp
# (options → results), assess.cpp (results → claims) and render.cpp (→ report).
tvsolve_layer(tvsolve_experiments experiments)
target_link_libraries(tvsolve_experiments PUBLIC tvsolve_report tvsolve_robots)
foreach(experiment table1 puma560 panda_clover serial_butterfly stewart study)
  target_sources(tvsolve_experiments PRIVATE
    ${experiment}/compute.cpp ${experiment}/assess.cpp ${experiment}/render.cpp)
endforeach()
target_sources(tvsolve_experiments PRIVATE
  common/claims.cpp common/method.cpp common/reporting.cpp common/tracking.cpp study/sweeps.cpp)
