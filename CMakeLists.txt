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
option(TVSOLVE_BUILD_EXAMPLES "Build the example programs (and run them as tests)" ON)
option(TVSOLVE_WERROR "Treat warnings in our own code as errors" OFF)
option(TVSOLVE_WITH_CERES "Autodiff problems and the ceres stepper (tvsolve::ceres), when Ceres is found" ON)
option(TVSOLVE_WITH_NLOPT "Gain tuning (tvsolve tune) with NLopt, when NLopt is found" ON)
# SPQR and CHOLMOD's supernodal module are GPL: OFF builds tvsolve without them (README).
option(TVSOLVE_WITH_SUITESPARSE "Build the SuiteSparse backends spqr and cholmod (GPL)" ON)
# Distributed runs (mpirun) and the petsc backend: PETSc 3.18 (pkg-config) with MPI.
option(TVSOLVE_WITH_PETSC "Build the PETSc layer (tvsolve::petsc: the petsc backend, MPI runs)" ON)
# URDF models and the urdf-tracking problem: urdfdom (liburdfdom-dev).
option(TVSOLVE_WITH_URDF "Build the URDF layer (tvsolve::urdf: urdf-tracking), when urdfdom is found" ON)
option(BUILD_SHARED_LIBS "Build the layers as shared libraries (default: static)" OFF)
# Code for this machine's instruction set (AVX2/AVX-512, FMA): faster large dense updates, but
# the binaries may not run elsewhere, and rounding may differ from the portable build's (FMA
# contraction, wider vectors: docs/benchmarks.md). Off by default, since binaries travel.
option(TVSOLVE_NATIVE "Compile every target with -march=native (not portable)" OFF)
# Sanitized builds (scripts/sanitize.sh): every target, the tests included, is
# instrumented, and the first report aborts the program (docs/reliability.md).
set(TVSOLVE_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined or thread (empty: none)")
# libFuzzer targets fuzz_* (tests/fuzz, scripts/fuzz.sh); needs clang (CXX=clang++-15).
option(TVSOLVE_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(TVSOLVE_SANITIZE)
  add_compile_options(-fsanitize=${TVSOLVE_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TVSOLVE_SANITIZE})
  # GCC's flow analysis sees through ASan's instrumentation badly: it reports "may be used
  # uninitialized" in std::map's destructor where the Release build sees nothing. The Release
  # build (-Werror, what CI builds first) keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND TVSOLVE_SANITIZE MATCHES "address")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(TVSOLVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TVSOLVE_FUZZ needs clang with libFuzzer: configure with CXX=clang++-15")
  endif()
  # Coverage for the fuzzer in every library; the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# For every target alike (the tests and benchmarks included): Eigen's templates are compiled
# once per translation unit, and units built for different instruction sets would give one
# program two definitions of them.
if(TVSOLVE_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native TVSOLVE_COMPILER_HAS_MARCH_NATIVE)
  if(NOT TVSOLVE_COMPILER_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "TVSOLVE_NATIVE=ON: ${CMAKE_CXX_COMPILER} does not accept -march=native")
  endif()
  add_compile_options(-march=native)
  # GCC 12 reports "'__Y' may be used uninitialized" inside its own AVX-512 intrinsics
  # (_mm256_undefined_pd, inlined into Eigen's predux): a false positive in a system header that
  # -Werror would make fatal. The portable build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(cmake/install.cmake)  # install rules, the package config, the version header

# Optional dependencies: a layer whose dependency is missing is left out, and what needs it says so.
if(TVSOLVE_WITH_CERES)
  find_package(Ceres 2.1 CONFIG QUIET)
  if(NOT Ceres_FOUND)
    message(STATUS "tvsolve: Ceres not found: no autodiff problems, no ceres stepper")
    set(TVSOLVE_WITH_CERES OFF)
  endif()
endif()
tvsolve_feature(ceres "${TVSOLVE_WITH_CERES}")
if(TVSOLVE_WITH_CERES)
  tvsolve_package_dependency(PUBLIC "Ceres 2.1 CONFIG")  # tvsolve::ceres links it publicly
endif()
if(TVSOLVE_WITH_NLOPT)
  find_package(NLopt 2.7 CONFIG QUIET)  # libnlopt-dev's NLopt::nlopt; nlopt.hpp wraps its C API
  if(NOT NLopt_FOUND OR NOT EXISTS "${NLOPT_INCLUDE_DIRS}/nlopt.hpp")
    message(STATUS "tvsolve: NLopt (with nlopt.hpp) not found: no gain tuning")
    set(TVSOLVE_WITH_NLOPT OFF)
  endif()
endif()
tvsolve_feature(nlopt "${TVSOLVE_WITH_NLOPT}")
if(TVSOLVE_WITH_NLOPT)
  tvsolve_package_dependency(PRIVATE "NLopt 2.7 CONFIG")  # a static tvsolve::experiments links it
endif()

# OpenMP parallelizes the large sparse problems and the batches (experiments/batch.cpp);
# without it the same code runs on one thread. Found once here for every layer that uses it.
if(NOT TARGET OpenMP::OpenMP_CXX)
  find_package(OpenMP COMPONENTS CXX)
endif()
if(TARGET OpenMP::OpenMP_CXX)
  tvsolve_package_dependency(PRIVATE "OpenMP COMPONENTS CXX")  # static layers link it
endif()
tvsolve_feature(openmp "${OpenMP_CXX_FOUND}")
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
  set(TVSOLVE_HAVE_SUITESPARSE ${SuiteSparse_FOUND})
else()
  # Not SuiteSparse_FOUND: Ceres' own find module may have set it, and OFF must mean off.
  set(TVSOLVE_HAVE_SUITESPARSE OFF)
endif()
tvsolve_feature(suitesparse "${TVSOLVE_HAVE_SUITESPARSE}")
set_property(GLOBAL APPEND PROPERTY TVSOLVE_HEADERS_OF_suitesparse suitesparse.hpp)
if(TVSOLVE_HAVE_SUITESPARSE)
  # Found again by the installed package through our module, installed beside its config.
  tvsolve_package_dependency(PRIVATE "SuiteSparse 5 COMPONENTS CHOLMOD SPQR")
  install(FILES cmake/FindSuiteSparse.cmake DESTINATION ${TVSOLVE_INSTALL_CMAKEDIR})
endif()

if(TVSOLVE_WITH_PETSC)
  find_package(PETSc 3.18)
  # MPI's C API through the CXX component (the project enables no C), without the C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(NOT PETSc_FOUND OR NOT MPI_CXX_FOUND)
    message(STATUS "tvsolve: PETSc or MPI not found: no petsc backend, no distributed runs "
                   "(install libpetsc-real-dev libopenmpi-dev openmpi-bin)")
  endif()
  if(PETSc_FOUND AND MPI_CXX_FOUND)
    set(TVSOLVE_HAVE_PETSC ON)
  else()
    set(TVSOLVE_HAVE_PETSC OFF)
  endif()
else()
  set(TVSOLVE_HAVE_PETSC OFF)
endif()
tvsolve_feature(petsc "${TVSOLVE_HAVE_PETSC}")
set_property(GLOBAL APPEND PROPERTY TVSOLVE_HEADERS_OF_petsc petsc.hpp)
if(TVSOLVE_HAVE_PETSC)
  # Private: the layer's header names neither PETSc nor MPI; a static build's consumer links them.
  tvsolve_package_dependency(PRIVATE "PETSc 3.18")
  tvsolve_package_dependency(PRIVATE "MPI COMPONENTS CXX")
  install(FILES cmake/FindPETSc.cmake DESTINATION ${TVSOLVE_INSTALL_CMAKEDIR})
endif()

set(TVSOLVE_HAVE_URDF OFF)
if(TVSOLVE_WITH_URDF)
  find_package(urdfdom CONFIG QUIET)
  if(urdfdom_FOUND)
    set(TVSOLVE_HAVE_URDF ON)
  else()
    message(STATUS "tvsolve: urdfdom not found: no URDF models (install liburdfdom-dev)")
  endif()
endif()
tvsolve_feature(urdf "${TVSOLVE_HAVE_URDF}")
set_property(GLOBAL APPEND PROPERTY TVSOLVE_HEADERS_OF_urdf urdf.hpp)
if(TVSOLVE_HAVE_URDF)
  tvsolve_package_dependency(PRIVATE "urdfdom CONFIG")  # a static tvsolve::urdf links it
endif()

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
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>  # the generated tvsolve/version.hpp
    # Implementation headers shared inside the tree (internal/tvsolve/): never installed, so an
    # in-tree target may include them and an installed consumer cannot (docs/library.md).
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/internal>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:tvsolve_warnings>)
  set_property(GLOBAL APPEND PROPERTY TVSOLVE_LAYERS ${target})  # for tvsolve_plugin_host
  tvsolve_install_layer(${target} ${alias})  # cmake/install.cmake
endfunction()

add_subdirectory(src/core)         # tvsolve::core — Problem, Stepper, the rules, simulate, plugin sets
add_subdirectory(backends)         # tvsolve::dense, ::sparse, ::suitesparse — the PseudoInverse backends
add_subdirectory(problems)         # tvsolve::problems, tvsolve::robots
add_subdirectory(solvers)          # tvsolve::ceres — autodiff problems, the ceres stepper (optional)
add_subdirectory(src/builtin)      # tvsolve::builtin — builtin_plugins()
add_subdirectory(src/report)       # tvsolve::report — files, CSV traces, figures
add_subdirectory(experiments)      # tvsolve::experiments — reproductions and studies

# Everything a library user needs, as one target.
add_library(tvsolve INTERFACE)
add_library(tvsolve::tvsolve ALIAS tvsolve)
target_link_libraries(tvsolve INTERFACE tvsolve_builtin tvsolve_report tvsolve_experiments)
tvsolve_install_layer(tvsolve tvsolve)
add_subdirectory(src/experiment_file)  # tvsolve::experiment_file — runs as TOML files (optional)

# Plugins as files (docs/architecture.md, "Plugins as files"). A plugin links tvsolve::plugin:
# tvsolve's headers, and with shared layers the layers themselves; with static layers nothing,
# its references to tvsolve resolving to the program that loads it, which holds every layer
# whole and exports its symbols (tvsolve_plugin_host): one copy of tvsolve in the process.
add_library(tvsolve_plugin INTERFACE)
add_library(tvsolve::plugin ALIAS tvsolve_plugin)
if(BUILD_SHARED_LIBS)
  target_link_libraries(tvsolve_plugin INTERFACE tvsolve)
else()
  target_link_libraries(tvsolve_plugin INTERFACE Eigen3::Eigen)
  target_include_directories(tvsolve_plugin INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endif()
tvsolve_install_layer(tvsolve_plugin plugin)
# A program (or Python module) that loads plugins: with static layers it links each whole and
# exports the symbols, so that a plugin finds any function of tvsolve's it calls.
function(tvsolve_plugin_host target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  if(NOT BUILD_SHARED_LIBS)
    get_property(layers GLOBAL PROPERTY TVSOLVE_LAYERS)
    set(archives)
    foreach(layer ${layers})
      list(APPEND archives $<TARGET_FILE:${layer}>)
    endforeach()
    target_link_options(${target} PRIVATE "LINKER:--whole-archive" ${archives}
                        "LINKER:--no-whole-archive")
    add_dependencies(${target} ${layers})
  endif()
endfunction()

find_package(CLI11 REQUIRED)
add_executable(tvsolve_cli)
set_target_properties(tvsolve_cli PROPERTIES OUTPUT_NAME tvsolve)
add_subdirectory(src/cli)
target_link_libraries(tvsolve_cli PRIVATE tvsolve CLI11::CLI11 tvsolve_warnings)
tvsolve_plugin_host(tvsolve_cli)
install(TARGETS tvsolve_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TVSOLVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The library guide's C++ examples, built in-tree here (scripts/consumer.sh builds them
  # against an installed tree) and run by the suite.
  add_subdirectory(examples/consumer)
  add_test(NAME "example: first_run" COMMAND first_run)
  add_test(NAME "example: own_problem" COMMAND own_problem)
  # The plugin example (docs/extending.md), built in-tree here and against an installed tree
  # by scripts/consumer.sh, loaded by each route.
  add_subdirectory(examples/plugin)
  set(example_plugin $<TARGET_FILE:tvsolve_example_plugin>)
  add_test(NAME "example plugin: finite differences" COMMAND breathing_sphere_fd_check)
  add_test(NAME "example plugin: TVSOLVE_PLUGIN_PATH, list" COMMAND tvsolve_cli list)
  set_tests_properties("example plugin: TVSOLVE_PLUGIN_PATH, list" PROPERTIES
    ENVIRONMENT "TVSOLVE_PLUGIN_PATH=${example_plugin}" PASS_REGULAR_EXPRESSION "breathing-sphere")
  add_test(NAME "example plugin: --plugin, run"
           COMMAND tvsolve_cli --plugin ${example_plugin} run --problem breathing-sphere --tf 1)
  add_test(NAME "example plugin: experiment file"
           COMMAND tvsolve_cli run ${PROJECT_BINARY_DIR}/examples/plugin/breathing-sphere.toml)
endif()
if(TVSOLVE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TVSOLVE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TVSOLVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(python)  # the Python module `tvsolve` (optional: TVSOLVE_PYTHON), its tests
if(TVSOLVE_BUILD_TESTS)
  add_subdirectory(tests/docs)  # every code block of README.md and docs/*.md (ctest -L docs)
endif()


# ---- Install and package (cmake/install.cmake): after every layer, so that the package
# config and the version header know which optional layers were compiled in.
tvsolve_write_package()
