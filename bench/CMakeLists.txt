find_package(benchmark REQUIRED)
file(GLOB TVSOLVE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(NOT TARGET tvsolve_ceres)  # autodiff needs the Ceres layer
  list(FILTER TVSOLVE_BENCH_SOURCES EXCLUDE REGEX "/bench_autodiff\\.cpp$")
endif()
foreach(src ${TVSOLVE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tvsolve benchmark::benchmark tvsolve_warnings)
endforeach()

# The sparse scaling benchmark at small sizes, report and figure included, in
# the default test suite; the full sweep is scripts/bench-sparse.sh.
if(TVSOLVE_BUILD_TESTS)
  add_test(NAME bench_sparse_small
           COMMAND bench_sparse --max-n=1000 --report=${CMAKE_BINARY_DIR}/bench-sparse-small)
  set_tests_properties(bench_sparse_small PROPERTIES TIMEOUT 600)
endif()
