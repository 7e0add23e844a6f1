target_sources(tvsolve PRIVATE random_smooth.cpp register.cpp)
