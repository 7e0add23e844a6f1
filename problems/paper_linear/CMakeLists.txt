target_sources(tvsolve PRIVATE paper_linear.cpp)
