target_sources(tvsolve_problems PRIVATE qp.cpp)
