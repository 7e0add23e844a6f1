target_sources(tvsolve_suitesparse PRIVATE
  cholmod.cpp
  cholmod_normal_factor.cpp
  register.cpp
  reproducible.cpp
  spqr.cpp)
