# A project outside the tvsolve tree, built against an installed tvsolve:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/tvsolve/is/installed
#   cmake --build build-consumer && ./build-consumer/first_run
# scripts/consumer.sh does this in CI, against a static and a shared install.
cmake_minimum_required(VERSION 3.20)
project(tvsolve_consumer LANGUAGES CXX)

# A build type of its own where none is given (built alone, not inside the tvsolve tree):
# without one CMake compiles with no optimization, and tvsolve's header-only parts (Eigen's
# products) run several times slower.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR AND NOT CMAKE_BUILD_TYPE
   AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release, RelWithDebInfo or MinSizeRel" FORCE)
endif()

# Inside the tvsolve tree (its test suite builds these examples too) the targets already exist.
if(NOT TARGET tvsolve::tvsolve)
  find_package(tvsolve 0.1 REQUIRED)
  message(STATUS "tvsolve ${tvsolve_VERSION} (${tvsolve_LIBRARY_KIND} libraries) from ${tvsolve_DIR}")
endif()

add_executable(first_run first_run.cpp)
target_link_libraries(first_run PRIVATE tvsolve::tvsolve)

add_executable(own_problem own_problem.cpp)
target_link_libraries(own_problem PRIVATE tvsolve::tvsolve)
