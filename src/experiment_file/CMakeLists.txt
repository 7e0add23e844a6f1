# tvsolve::experiment_file — runs as TOML files (toml++ 3, Debian's libtomlplusplus-dev).
# Always built, so that every front end calls the same functions: without toml++ they throw,
# saying so (no_toml.cpp), and `tvsolve run FILE.toml` reports it as bad input.
find_package(tomlplusplus 3 QUIET)
tvsolve_feature(toml "${tomlplusplus_FOUND}")
tvsolve_layer(tvsolve_experiment_file experiment_file)
target_link_libraries(tvsolve_experiment_file PUBLIC tvsolve_core)
target_link_libraries(tvsolve INTERFACE tvsolve_experiment_file)
if(tomlplusplus_FOUND)
  target_link_libraries(tvsolve_experiment_file PRIVATE tomlplusplus::tomlplusplus)
  target_compile_definitions(tvsolve_experiment_file INTERFACE TVSOLVE_HAVE_TOML)
  target_sources(tvsolve_experiment_file PRIVATE read_experiment.cpp write_experiment.cpp)
  tvsolve_package_dependency(PRIVATE "tomlplusplus 3")
else()
  target_sources(tvsolve_experiment_file PRIVATE no_toml.cpp)
endif()
