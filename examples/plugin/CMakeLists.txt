# A plugin outside the tvsolve tree (docs/extending.md walks through it), built against an
# installed tvsolve:
#   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=/where/tvsolve/is/installed
#   cmake --build build-plugin
#   tvsolve --plugin build-plugin/libtvsolve_example_plugin.so run --problem breathing-sphere
# scripts/consumer.sh does this in CI, against a static and a shared install.
cmake_minimum_required(VERSION 3.20)
project(tvsolve_example_plugin LANGUAGES CXX)

# Inside the tvsolve tree (its test suite builds this example too) the targets already exist.
if(NOT TARGET tvsolve::tvsolve)
  find_package(tvsolve 0.1 REQUIRED)
endif()

# The plugin: a MODULE library (loaded, never linked) on tvsolve::plugin, which gives tvsolve's
# headers and leaves its code to the program that loads the plugin.
add_library(tvsolve_example_plugin MODULE plugin.cpp breathing_sphere.cpp)
target_link_libraries(tvsolve_example_plugin PRIVATE tvsolve::plugin)
set_target_properties(tvsolve_example_plugin PROPERTIES CXX_STANDARD 17
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The problem's finite-difference check: an ordinary program on the library, with the
# installed test helper tvsolve/testing/fd_check.hpp.
add_executable(breathing_sphere_fd_check fd_check.cpp breathing_sphere.cpp)
target_link_libraries(breathing_sphere_fd_check PRIVATE tvsolve::tvsolve)
set_target_properties(breathing_sphere_fd_check PROPERTIES CXX_STANDARD 17)

# The experiment file beside the plugin it names (its path is relative to the file).
configure_file(breathing-sphere.toml ${CMAKE_CURRENT_BINARY_DIR}/breathing-sphere.toml COPYONLY)
