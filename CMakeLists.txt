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
# SPQR and CHOLMOD's supernodal module are GPL: OFF builds tvsolve without them (README).
option(TVSOLVE_WITH_SUITESPARSE "Build the SuiteSparse backends spqr and cholmod (GPL)" ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# OpenMP parallelizes the large sparse problems and the batches; without it the
# same code runs on one thread. Found once here for every layer that uses it.
if(NOT TARGET OpenMP::OpenMP_CXX)
  find_package(OpenMP COMPONENTS CXX)
endif()
# Links OpenMP privately into `target` when it was found. Our own loops are
# the parallel ones: Eigen's threading stays off, so that every translation
# unit compiles Eigen's templates alike (one definition of each) and no dense
# result depends on the number of threads.
function(tvsolve_use_openmp target)
  if(TARGET OpenMP::OpenMP_CXX)
    target_link_libraries(${target} PRIVATE OpenMP::OpenMP_CXX)
    target_compile_definitions(${target} PRIVATE EIGEN_DONT_PARALLELIZE)
  endif()
endfunction()

if(TVSOLVE_WITH_SUITESPARSE)
  find_package(SuiteSparse 5 COMPONENTS CHOLMOD SPQR)
  if(NOT SuiteSparse_FOUND)
    message(WARNING "SuiteSparse (CHOLMOD, SPQR) not found: the spqr and cholmod backends are "
                    "left out (install libsuitesparse-dev, or set TVSOLVE_WITH_SUITESPARSE=OFF)")
  endif()
endif()
set(TVSOLVE_HAVE_SUITESPARSE ${SuiteSparse_FOUND})

# Warnings for our own targets only.
add_library(tvsolve_warnings INTERFACE)
target_compile_options(tvsolve_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${TVSOLVE_WERROR}>:-Werror>)

# One library per layer (docs/architecture.md), each usable as tvsolve::NAME;
# a layer links only the layers below it.
function(tvsolve_layer target alias)
  add_library(${target})
  add_library(tvsolve::${alias} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${target} PRIVATE tvsolve_warnings)
endfunction()

add_subdirectory(src/core)         # tvsolve::core — Problem, Stepper, the rules, simulate, plugin sets
add_subdirectory(backends)         # tvsolve::dense, ::sparse, ::suitesparse — the PseudoInverse backends
add_subdirectory(problems)         # tvsolve::problems, tvsolve::robots
add_subdirectory(src/builtin)      # tvsolve::builtin — builtin_plugins()
add_subdirectory(src/report)       # tvsolve::report — files, CSV traces, figures
add_subdirectory(experiments)      # tvsolve::experiments — reproductions and studies

# Everything a library user needs, as one target.
add_library(tvsolve INTERFACE)
add_library(tvsolve::tvsolve ALIAS tvsolve)
target_link_libraries(tvsolve INTERFACE tvsolve_builtin tvsolve_report tvsolve_experiments)

find_package(CLI11 REQUIRED)
add_executable(tvsolve_cli)
set_target_properties(tvsolve_cli PROPERTIES OUTPUT_NAME tvsolve)
add_subdirectory(src/cli)
target_link_libraries(tvsolve_cli PRIVATE tvsolve CLI11::CLI11 tvsolve_warnings)

if(TVSOLVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TVSOLVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
