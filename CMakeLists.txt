cmake_minimum_required(VERSION 3.20)
project(tvsolve VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TVSOLVE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TVSOLVE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TVSOLVE_WERROR "Treat warnings in our own code as errors" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

# Warnings for our own targets only.
add_library(tvsolve_warnings INTERFACE)
target_compile_options(tvsolve_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${TVSOLVE_WERROR}>:-Werror>)

add_library(tvsolve)
target_include_directories(tvsolve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tvsolve PUBLIC Eigen3::Eigen PRIVATE tvsolve_warnings)

add_subdirectory(src/core)
add_subdirectory(backends)
add_subdirectory(problems)

add_executable(tvsolve_cli)
set_target_properties(tvsolve_cli PROPERTIES OUTPUT_NAME tvsolve)
add_subdirectory(src/cli)
target_link_libraries(tvsolve_cli PRIVATE tvsolve CLI11::CLI11 tvsolve_warnings)
string(TOUPPER "${CMAKE_BUILD_TYPE}" TVSOLVE_BUILD_TYPE_UPPER)
target_compile_definitions(tvsolve_cli PRIVATE
  TVSOLVE_BUILD_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${TVSOLVE_BUILD_TYPE_UPPER}}")

if(TVSOLVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TVSOLVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
