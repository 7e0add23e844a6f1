find_package(benchmark REQUIRED)
file(GLOB TVSOLVE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(NOT TARGET tvsolve_ceres)  # autodiff needs the Ceres layer
  list(FILTER TVSOLVE_BENCH_SOURCES EXCLUDE REGEX "/bench_autodiff\\.cpp$")
endif()
# bench_dense_large links the layers it times and no more, so that a second (native) build tree
# builds it quickly (scripts/bench-dense-large.sh).
list(FILTER TVSOLVE_BENCH_SOURCES EXCLUDE REGEX "/bench_dense_large\\.cpp$")
# Of the report layer it needs the machine line alone: that one file, not the layer.
add_executable(bench_dense_large bench_dense_large.cpp ${PROJECT_SOURCE_DIR}/src/report/machine.cpp)
target_link_libraries(bench_dense_large PRIVATE tvsolve_dense tvsolve_problems benchmark::benchmark
                      tvsolve_warnings)
foreach(src ${TVSOLVE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tvsolve benchmark::benchmark tvsolve_warnings)
endforeach()

# bench_dense's cases run a fixed number of times with callgrind's instrumentation around the
# loop (scripts/count-instructions.sh writes docs/results/instruction-counts.md); it needs
# valgrind's client-request header (the Debian package valgrind), and without it is left out.
find_path(TVSOLVE_CALLGRIND_INCLUDE_DIR valgrind/callgrind.h)
if(TVSOLVE_CALLGRIND_INCLUDE_DIR)
  add_executable(instruction_counts instruction_counts.cpp)
  target_include_directories(instruction_counts SYSTEM PRIVATE ${TVSOLVE_CALLGRIND_INCLUDE_DIR})
  target_link_libraries(instruction_counts PRIVATE tvsolve tvsolve_warnings)
  if(TVSOLVE_BUILD_TESTS)
    # Outside valgrind the client requests do nothing: the cases run, briefly.
    add_test(NAME "bench: instruction_counts, every case" COMMAND ${CMAKE_COMMAND}
             -DPROGRAM=$<TARGET_FILE:instruction_counts>
             -P ${CMAKE_CURRENT_SOURCE_DIR}/check_instruction_counts.cmake)
  endif()
endif()

# Orocos KDL is a peer in bench_dense; without it the KDL rows are left out.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(bench_dense SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_dense PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(bench_dense PRIVATE TVSOLVE_BENCH_HAVE_KDL)
endif()

# tvsolve's joint-limited IK against KDL's ChainIkSolverPos_NR_JL on the shipped URDF models
# (scripts/bench-ik-limits.sh writes docs/results/ik-limits.md): needs KDL and the URDF layer.
if(orocos_kdl_FOUND AND TARGET tvsolve_urdf)
  add_executable(ik_limits ik_limits.cpp)
  target_link_libraries(ik_limits PRIVATE tvsolve ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES}
                        tvsolve_warnings)
  target_include_directories(ik_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_include_directories(ik_limits SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS}
                             ${urdfdom_INCLUDE_DIRS})
  target_compile_definitions(ik_limits PRIVATE TVSOLVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TVSOLVE_BUILD_TESTS)
    add_test(NAME "bench: ik_limits --quick" COMMAND ik_limits --quick --out
             ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endif()

# bench_dense_large sets the thread count of tvsolve's OpenMP loops (1 and 2 threads).
tvsolve_use_openmp(bench_dense_large)
# bench_sparse's triad streams on the threads the backends' loops use.
tvsolve_use_openmp(bench_sparse)

# CI runs bench_dense at a reduced size, report included, so that the benchmarks and the report
# writer keep working; its figures mean nothing on a busy test machine.
if(TVSOLVE_BUILD_TESTS)
  add_test(NAME "bench: bench_dense --quick" COMMAND bench_dense --quick --benchmark_min_time=0.01
           --report ${CMAKE_CURRENT_BINARY_DIR}/quick-report)
  add_test(NAME "bench: bench_dense_large --quick" COMMAND bench_dense_large --quick
           --benchmark_min_time=0.01 --report ${CMAKE_CURRENT_BINARY_DIR} --label quick)
endif()

# The sparse scaling benchmark at small sizes, report and figure included, in
# the default test suite; the full sweep is scripts/bench-sparse.sh.
if(TVSOLVE_BUILD_TESTS)
  add_test(NAME bench_sparse_small
           COMMAND bench_sparse --max-n=1000 --report=${CMAKE_BINARY_DIR}/bench-sparse-small)
  set_tests_properties(bench_sparse_small PROPERTIES TIMEOUT 600 FIXTURES_SETUP sparse_small_report)
  # Its report has the bandwidth floor and the first-sample study (issue 22), and a warm run
  # (the analysis taken from the cache) gave the cold run's x bit for bit.
  add_test(NAME bench_sparse_small_report
           COMMAND ${CMAKE_COMMAND} -DREPORT=${CMAKE_BINARY_DIR}/bench-sparse-small/sparse-scaling.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sparse_report.cmake)
  set_tests_properties(bench_sparse_small_report PROPERTIES FIXTURES_REQUIRED sparse_small_report)
endif()

# Strong scaling across MPI ranks (scripts/bench-distributed.sh): a program started by mpirun.
if(TARGET tvsolve_petsc)
  add_executable(petsc_scaling petsc_scaling.cpp)
  target_link_libraries(petsc_scaling PRIVATE tvsolve MPI::MPI_CXX tvsolve_warnings)
endif()

# The figure of docs/results/distributed-scaling.md, drawn from its CSV (no PETSc, no MPI:
# scripts/bench-distributed.sh --report-only); the test draws it from the committed CSV.
add_executable(distributed_scaling_figure distributed_scaling_figure.cpp)
target_link_libraries(distributed_scaling_figure PRIVATE tvsolve tvsolve_warnings)
if(TVSOLVE_BUILD_TESTS)
  add_test(NAME distributed_scaling_figure
           COMMAND distributed_scaling_figure ${PROJECT_SOURCE_DIR}/docs/results/distributed-scaling.csv
                   ${CMAKE_CURRENT_BINARY_DIR})
endif()
