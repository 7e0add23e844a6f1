#!/usr/bin/env bash
# Builds and runs the Google Benchmark programs; writes their output, with the
# machine, compiler and flags, to out/bench/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/machine-info.sh
out="${1:-out/bench}"
mkdir -p "$out"
bash scripts/build.sh -DTVSOLVE_BUILD_BENCHMARKS=ON
machine_info > "$out/machine.txt"
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  "$b" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
       --benchmark_out="$out/$(basename "$b").json" --benchmark_out_format=json | tee "$out/$(basename "$b").txt"
done
echo "benchmarks written to $out/"
