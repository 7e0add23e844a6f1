target_sources(tvsolve_problems PRIVATE matrix_sqrt.cpp)
