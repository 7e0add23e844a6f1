# The runs across MPI ranks: one Catch2 program that ctest starts under mpirun -n 2
# (tests/mpi/test_mpi_runs.cpp), and the CLI under mpirun (cli_traces.py, batch_ranks.py).
add_executable(tvsolve_mpi_tests test_mpi_runs.cpp)
target_link_libraries(tvsolve_mpi_tests PRIVATE tvsolve tvsolve_test_main tvsolve_warnings)

# How mpirun runs here and in CI (docs/distributed.md): Open MPI refuses root
# without its two variables, and needs --oversubscribe where fewer cores than
# ranks are free; the shared-memory and loopback transports need no network.
set(TVSOLVE_MPIEXEC_FLAGS "" CACHE STRING "Extra flags for mpiexec in the MPI tests")
if(NOT TVSOLVE_MPIEXEC_FLAGS AND MPI_CXX_LIBRARY_VERSION_STRING MATCHES "Open MPI")
  set(TVSOLVE_MPIEXEC_FLAGS --oversubscribe)
endif()
# OMPI_MCA_rmaps_base_oversubscribe: --oversubscribe for Open MPI wherever MPI_CXX_LIBRARY_-
# VERSION_STRING is not known in this folder (the flag above is then empty; -n 3 on 2 cores).
set(TVSOLVE_MPI_ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader;OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1")
add_test(NAME "mpi: 2 ranks"
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${TVSOLVE_MPIEXEC_FLAGS}
                 ${MPIEXEC_PREFLAGS} $<TARGET_FILE:tvsolve_mpi_tests> ${MPIEXEC_POSTFLAGS})
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME "mpi: tvsolve run under mpirun -n 2"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_traces.py
                 $<TARGET_FILE:tvsolve_cli> ${MPIEXEC_EXECUTABLE} ${TVSOLVE_MPIEXEC_FLAGS})
add_test(NAME "mpi: SIGINT under mpirun -n 2 stops every rank with 130"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.py
                 $<TARGET_FILE:tvsolve_cli> ${MPIEXEC_EXECUTABLE} ${TVSOLVE_MPIEXEC_FLAGS})
add_test(NAME "mpi: tvsolve batch under mpirun -n 3 writes the one-process CSV"
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_ranks.py
                 $<TARGET_FILE:tvsolve_cli> ${MPIEXEC_EXECUTABLE} ${TVSOLVE_MPIEXEC_FLAGS})
set_tests_properties("mpi: 2 ranks" "mpi: tvsolve run under mpirun -n 2"
                     "mpi: tvsolve batch under mpirun -n 3 writes the one-process CSV"
                     "mpi: SIGINT under mpirun -n 2 stops every rank with 130" PROPERTIES
                     ENVIRONMENT "${TVSOLVE_MPI_ENVIRONMENT}" PROCESSORS 2 TIMEOUT 300)
