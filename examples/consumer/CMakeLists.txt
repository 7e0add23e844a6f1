# A project outside the tvsolve tree, built against an installed tvsolve:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/tvsolve/is/installed
#   cmake --build build-consumer && ./build-consumer/first_run
# scripts/consumer.sh does this in CI, against a static and a shared install.
cmake_minimum_required(VERSION 3.20)
project(tvsolve_consumer LANGUAGES CXX)

# Inside the tvsolve tree (its test suite builds these examples too) the targets already exist.
if(NOT TARGET tvsolve::tvsolve)
  find_package(tvsolve 0.1 REQUIRED)
  message(STATUS "tvsolve ${tvsolve_VERSION} (${tvsolve_LIBRARY_KIND} libraries) from ${tvsolve_DIR}")
endif()

add_executable(first_run first_run.cpp)
target_link_libraries(first_run PRIVATE tvsolve::tvsolve)

add_executable(own_problem own_problem.cpp)
target_link_libraries(own_problem PRIVATE tvsolve::tvsolve)
