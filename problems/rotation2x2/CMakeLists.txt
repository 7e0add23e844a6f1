target_sources(tvsolve_problems PRIVATE rotation2x2.cpp)
