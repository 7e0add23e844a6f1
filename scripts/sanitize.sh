#!/usr/bin/env bash
# The test suite under sanitizers; the first report of any of them fails it.
#
#   bash scripts/sanitize.sh            AddressSanitizer + UndefinedBehaviorSanitizer (g++),
#                                       build-asan/: every test of the default suite
#   bash scripts/sanitize.sh thread     ThreadSanitizer (clang++-14, libomp with its Archer
#                                       annotations), build-tsan/: the tests tagged [parallel]
#
# Extra arguments go to cmake. JOBS sets the build and test parallelism (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-address}"
[ $# -gt 0 ] && shift
jobs="${JOBS:-$(nproc)}"
# Optimized, with Eigen's assertions kept (no NDEBUG): an index out of range aborts too.
common=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
        -DTVSOLVE_BUILD_BENCHMARKS=OFF)

case "$mode" in
  address)
    cmake -S . -B build-asan "${common[@]}" -DTVSOLVE_WERROR=ON \
          -DTVSOLVE_SANITIZE=address,undefined "$@"
    cmake --build build-asan -j "$jobs" --target tvsolve_cli tvsolve_tests tvsolve_core_tests
    export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800
    ;;
  thread)
    # The OpenMP paths only: without a [parallel] test there is nothing to race.
    if ! grep -rqsF '[parallel]' tests; then
      echo "sanitize thread: no test is tagged [parallel] yet; nothing to run"
      exit 0
    fi
    CXX=clang++-14 cmake -S . -B build-tsan "${common[@]}" -DTVSOLVE_SANITIZE=thread "$@"
    cmake --build build-tsan -j "$jobs" --target tvsolve_cli tvsolve_tests tvsolve_core_tests
    # libomp is not instrumented; Archer tells TSan about its barriers and tasks.
    archer=$(ls /usr/lib/llvm-14/lib/libarcher.so 2>/dev/null || true)
    export OMP_TOOL_LIBRARIES="$archer"
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1"
    export OMP_NUM_THREADS="${OMP_NUM_THREADS:-4}"
    for suite in build-tsan/tests/tvsolve_core_tests build-tsan/tests/tvsolve_tests; do
      if "$suite" --list-tests "[parallel]" | grep -q "^  [^ ]"; then
        "$suite" "[parallel]"
      fi
    done
    ;;
  *)
    echo "usage: bash scripts/sanitize.sh [address|thread] [cmake arguments…]" >&2
    exit 2
    ;;
esac
