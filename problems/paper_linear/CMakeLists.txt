target_sources(tvsolve_problems PRIVATE paper_linear.cpp)
