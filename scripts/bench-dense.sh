#!/usr/bin/env bash
# Builds bench/bench_dense and runs it in full, writing docs/results/performance.md, .csv and
# .png (or into the folder given as $1): the dense hot path against its floors and peers, every
# ratio taken between two figures of this one run. Extra arguments go to Google Benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/results}"
shift || true
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTVSOLVE_WERROR=ON -DTVSOLVE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j "$(nproc)" --target bench_dense
mkdir -p "$out"
./build/bench/bench_dense --report "$out" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true "$@"
