target_sources(tvsolve PRIVATE position_tracking.cpp velocity_tracking.cpp)
