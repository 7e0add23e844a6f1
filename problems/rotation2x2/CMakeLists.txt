target_sources(tvsolve PRIVATE rotation2x2.cpp)
