find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's main, compiled once for every test program of the tree (its object takes longer to
# compile than any test file: 20 s at -O3 here).
add_library(tvsolve_test_main OBJECT main.cpp)
target_link_libraries(tvsolve_test_main PUBLIC Catch2::Catch2)

# The core alone: no plugin layer is linked, so the core cannot come to depend on one.
file(GLOB TVSOLVE_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
add_executable(tvsolve_core_tests ${TVSOLVE_CORE_TEST_SOURCES})
target_link_libraries(tvsolve_core_tests PRIVATE tvsolve_core tvsolve_test_main tvsolve_warnings)
catch_discover_tests(tvsolve_core_tests TEST_PREFIX "core: ")

# Everything else: one executable; each test_*.cpp adds its cases. Tests that need an optional
# oracle (KDL) add their own sources below.
file(GLOB TVSOLVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER TVSOLVE_TEST_SOURCES EXCLUDE REGEX "/test_allocations[^/]*$")
# Tests of an optional layer run only when it is built.
if(NOT TARGET tvsolve_ceres)
  list(FILTER TVSOLVE_TEST_SOURCES EXCLUDE REGEX "/test_(autodiff|ceres)[^/]*\\.cpp$")
endif()
if(NOT TVSOLVE_WITH_NLOPT)
  list(FILTER TVSOLVE_TEST_SOURCES EXCLUDE REGEX "/test_tune[^/]*\\.cpp$")
endif()
if(NOT TARGET tvsolve_petsc)
  list(FILTER TVSOLVE_TEST_SOURCES EXCLUDE REGEX "/test_petsc[^/]*\\.cpp$")
endif()
if(NOT TARGET tvsolve_urdf)
  list(FILTER TVSOLVE_TEST_SOURCES EXCLUDE REGEX "/test_urdf[^/]*\\.cpp$")
endif()
add_executable(tvsolve_tests ${TVSOLVE_TEST_SOURCES})
# test_plugins.cpp loads plugins into the test program itself, as the tool does.
tvsolve_plugin_host(tvsolve_tests)
add_subdirectory(plugins)
set(TVSOLVE_TEST_PLUGINS kinds other_version other_layout clash)
foreach(plugin ${TVSOLVE_TEST_PLUGINS})
  string(TOUPPER ${plugin} upper)
  target_compile_definitions(tvsolve_tests PRIVATE
    TVSOLVE_TEST_${upper}_PLUGIN="$<TARGET_FILE:tvsolve_test_${plugin}_plugin>")
  add_dependencies(tvsolve_tests tvsolve_test_${plugin}_plugin)
endforeach()
target_compile_definitions(tvsolve_tests PRIVATE
  TVSOLVE_TEST_NOT_A_PLUGIN="$<TARGET_FILE:tvsolve_test_not_a_plugin>")
add_dependencies(tvsolve_tests tvsolve_test_not_a_plugin)
if(TVSOLVE_WITH_NLOPT)
  target_compile_definitions(tvsolve_tests PRIVATE TVSOLVE_HAVE_NLOPT)  # `tvsolve tune` is built
endif()
target_include_directories(tvsolve_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tvsolve_tests PRIVATE tvsolve tvsolve_cli_flags tvsolve_test_main tvsolve_warnings)
# Orocos KDL is the oracle of test_kdl_oracle.cpp, and a test-only dependency.
find_package(orocos_kdl REQUIRED)
target_include_directories(tvsolve_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(tvsolve_tests PRIVATE ${orocos_kdl_LIBRARIES})
# urdfdom parses the shipped models for the KDL oracle of test_urdf_models.cpp.
if(TARGET tvsolve_urdf)
  target_include_directories(tvsolve_tests SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(tvsolve_tests PRIVATE ${urdfdom_LIBRARIES})
endif()
target_compile_definitions(tvsolve_tests PRIVATE
  TVSOLVE_CLI_PATH="$<TARGET_FILE:tvsolve_cli>" TVSOLVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TVSOLVE_NATIVE_BUILD=$<BOOL:${TVSOLVE_NATIVE}>)  # what `tvsolve --version` must say
add_dependencies(tvsolve_tests tvsolve_cli)
if(TVSOLVE_HAVE_SUITESPARSE)
  target_compile_definitions(tvsolve_tests PRIVATE TVSOLVE_HAVE_SUITESPARSE)
  # test_heap_independence.cpp reads SuiteSparse's allocator through SuiteSparse_config.h.
  target_link_libraries(tvsolve_tests PRIVATE SuiteSparse::SuiteSparse_config)
endif()
# The sparse tests set the thread count (omp_set_num_threads) to compare 1 and 2 threads.
tvsolve_use_openmp(tvsolve_tests)
# The test cases tagged [long] (the longest under the sanitizers: whole reproductions, runs
# through the tool) get a high COST, so that `ctest -j` starts them first and the short ones
# fill the other slots, instead of the longest running alone at the end.
# Under the sanitizers the cases tagged [unsanitized] stay out: they repeat, at full size, work
# that another case runs there (docs/reliability.md, "Sanitizers").
if(TVSOLVE_SANITIZE)
  set(tvsolve_sanitizer_skip "~[unsanitized]")
endif()
catch_discover_tests(tvsolve_tests TEST_SPEC "[long]${tvsolve_sanitizer_skip}" PROPERTIES COST 1000)
# Hidden cases ([.]) stay out: an exclusion alone would list them (Catch2 2.13).
catch_discover_tests(tvsolve_tests TEST_SPEC "~[long]~[.]${tvsolve_sanitizer_skip}")

# The runs across MPI ranks (tests/mpi): their own program, run by ctest under mpirun.
if(TARGET tvsolve_petsc)
  add_subdirectory(mpi)
  # PETSC_OPTIONS from the environment reaches each backend (tests/test_petsc_options.cpp),
  # and what the backends used is not reported unused at exit (-options_left).
  add_test(NAME "petsc: PETSC_OPTIONS reaches each backend" COMMAND tvsolve_tests "[petsc-env]")
  set_tests_properties("petsc: PETSC_OPTIONS reaches each backend" PROPERTIES
    ENVIRONMENT "PETSC_OPTIONS=-options_left -ksp_max_it 1 -pc_hypre_boomeramg_coarsen_type nonesuch"
    FAIL_REGULAR_EXPRESSION "Option left")
endif()

# Heap allocations are counted by replacing malloc and operator new, in an executable of its own
# so that the other tests run on the ordinary allocator. Not in a sanitizer build: ASan and TSan
# replace the allocator themselves.
if(NOT TVSOLVE_SANITIZE)
  add_executable(tvsolve_allocation_tests test_allocations.cpp test_allocations_counter.cpp)
  target_link_libraries(tvsolve_allocation_tests PRIVATE tvsolve tvsolve_test_main
                                                         tvsolve_warnings)
  # The real-time example's tick (examples/realtime_tick.hpp) is counted here too.
  target_include_directories(tvsolve_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_compile_definitions(tvsolve_allocation_tests PRIVATE
                             TVSOLVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(tvsolve_allocation_tests TEST_PREFIX "alloc: ")
endif()

# The soak of scripts/soak.sh: built on request only, never run by ctest.
add_executable(tvsolve_soak EXCLUDE_FROM_ALL soak/soak.cpp)
target_link_libraries(tvsolve_soak PRIVATE tvsolve tvsolve_warnings)

# The tests tagged [parallel] (threads, OpenMP), alone: what scripts/sanitize.sh thread builds
# and runs under ThreadSanitizer, so that job compiles only the files that hold such tests.
# Built on request only; a new file with a [parallel] test joins at the next configure.
set(TVSOLVE_PARALLEL_TEST_SOURCES)
foreach(source ${TVSOLVE_CORE_TEST_SOURCES} ${TVSOLVE_TEST_SOURCES})
  file(STRINGS "${source}" tagged REGEX "\\[parallel\\]")
  if(tagged)
    list(APPEND TVSOLVE_PARALLEL_TEST_SOURCES "${source}")
  endif()
endforeach()
add_executable(tvsolve_parallel_tests EXCLUDE_FROM_ALL ${TVSOLVE_PARALLEL_TEST_SOURCES})
target_include_directories(tvsolve_parallel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tvsolve_parallel_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(tvsolve_parallel_tests PRIVATE tvsolve tvsolve_test_main tvsolve_warnings
                                                     ${orocos_kdl_LIBRARIES})
tvsolve_use_openmp(tvsolve_parallel_tests)
target_compile_definitions(tvsolve_parallel_tests PRIVATE
  TVSOLVE_CLI_PATH="$<TARGET_FILE:tvsolve_cli>" TVSOLVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
