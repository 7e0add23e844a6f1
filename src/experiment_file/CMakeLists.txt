# tvsolve::experiment_file — runs as TOML files (toml++ 3, Debian's libtomlplusplus-dev).
# Optional: without toml++ the layer is left out and `tvsolve run FILE.toml` says so.
find_package(tomlplusplus 3 QUIET)
tvsolve_feature(toml "${tomlplusplus_FOUND}")
set_property(GLOBAL APPEND PROPERTY TVSOLVE_HEADERS_OF_toml experiment_file.hpp)
if(tomlplusplus_FOUND)
  tvsolve_layer(tvsolve_experiment_file experiment_file)
  target_link_libraries(tvsolve_experiment_file PUBLIC tvsolve_core PRIVATE tomlplusplus::tomlplusplus)
  target_compile_definitions(tvsolve_experiment_file INTERFACE TVSOLVE_HAVE_TOML)
  target_sources(tvsolve_experiment_file PRIVATE read_experiment.cpp write_experiment.cpp)
  tvsolve_package_dependency(PRIVATE "tomlplusplus 3")
  target_link_libraries(tvsolve INTERFACE tvsolve_experiment_file)
endif()
