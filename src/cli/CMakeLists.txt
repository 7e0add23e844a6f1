# The flags that describe a run, in a library of their own so that the tests parse command lines
# in-process (tests/test_run_description.cpp).
add_library(tvsolve_cli_flags STATIC plugin_flags.cpp run_flags.cpp)
target_link_libraries(tvsolve_cli_flags PUBLIC tvsolve CLI11::CLI11 PRIVATE tvsolve_warnings)
target_include_directories(tvsolve_cli_flags PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tvsolve_cli PRIVATE tvsolve_cli_flags)
target_sources(tvsolve_cli PRIVATE
  main.cpp
  batch_command.cpp
  list_command.cpp
  reproduce_command.cpp
  plot_command.cpp
  run_command.cpp
  study_command.cpp
  tune_command.cpp)
