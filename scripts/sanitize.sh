#!/usr/bin/env bash
# The test suite under sanitizers; the first report of any of them fails it.
#
#   bash scripts/sanitize.sh            AddressSanitizer + UndefinedBehaviorSanitizer (clang++-14),
#                                       build-asan/: every test of the default suite
#   bash scripts/sanitize.sh thread     ThreadSanitizer (clang++-14, libomp with its Archer
#                                       annotations), build-tsan/: the tests tagged [parallel]
#
# Only the tests and what they run are built: no benchmarks, no Python module, no example
# programs (CI time; the normal build runs those).
#
# Extra arguments go to cmake. JOBS sets the build and test parallelism (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/generator.sh
mode="${1:-address}"
[ $# -gt 0 ] && shift
jobs="${JOBS:-$(nproc)}"
# Optimized, with Eigen's assertions kept (no NDEBUG): an index out of range aborts too. Line
# tables only (-g1): the reports keep file:line, and a test file compiles in 0.69x the time of
# -g with a 3.6x smaller object (test_backend_conformance.cpp, measured).
# Without the PETSc layer: Open MPI and PETSc are not instrumented, and what they keep until exit
# reads as leaks and races that are not ours (docs/reliability.md); test.sh runs that layer.
common=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
        -DTVSOLVE_BUILD_BENCHMARKS=OFF -DTVSOLVE_BUILD_EXAMPLES=OFF -DTVSOLVE_PYTHON=OFF
        -DTVSOLVE_WITH_PETSC=OFF)

case "$mode" in
  address)
    # clang: this build takes 0.70x the compile CPU time of g++ 12 with the same sanitizers
    # (measured over its 160 files); clang 14 because its libomp headers are installed.
    CXX=clang++-14 cmake -S . -B build-asan "${common[@]}" -DTVSOLVE_WERROR=ON \
          -DTVSOLVE_SANITIZE=address,undefined "$@"
    # The suite: both test programs, the tool they drive, the library guide's two examples and
    # the plugin example (docs/extending.md) with its finite-difference check.
    cmake --build build-asan -j "$jobs" --target tvsolve_cli tvsolve_tests tvsolve_core_tests \
          first_run own_problem tvsolve_example_plugin breathing_sphere_fd_check
    export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
    # urdfdom's own leak on a cyclic URDF (scripts/lsan-suppressions.txt says which).
    export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800
    ;;
  thread)
    # The threaded and OpenMP paths: the tests tagged [parallel], in a program of their own
    # (tests/CMakeLists.txt collects the files that hold one).
    if ! grep -rqsF '[parallel]' tests; then
      echo "sanitize thread: no test is tagged [parallel] yet; nothing to run"
      exit 0
    fi
    CXX=clang++-14 cmake -S . -B build-tsan "${common[@]}" -DTVSOLVE_SANITIZE=thread "$@"
    cmake --build build-tsan -j "$jobs" --target tvsolve_parallel_tests
    # libomp is not instrumented; Archer tells TSan about its barriers and tasks.
    archer=$(ls /usr/lib/llvm-14/lib/libarcher.so 2>/dev/null || true)
    export OMP_TOOL_LIBRARIES="$archer"
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1"
    export OMP_NUM_THREADS="${OMP_NUM_THREADS:-4}"
    build-tsan/tests/tvsolve_parallel_tests "[parallel]"
    ;;
  *)
    echo "usage: bash scripts/sanitize.sh [address|thread] [cmake arguments…]" >&2
    exit 2
    ;;
esac
