#!/usr/bin/env bash
# Measures what automatic differentiation costs against the hand-written derivatives
# (bench/bench_autodiff) and writes docs/results/autodiff-cost.csv (or $1), which
# docs/autodiff.md's table quotes, and the machine it ran on beside it (…-machine.txt).
# Needs the benchmarks built: cmake --build build --target bench_autodiff.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/machine-info.sh
csv="${1:-docs/results/autodiff-cost.csv}"
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
./build/bench/bench_autodiff --benchmark_min_time=0.3 --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true --benchmark_out="$json" --benchmark_out_format=json
machine_info > "${csv%.csv}-machine.txt"
# One row per benchmark: its median CPU time and its ratio to the hand-written problem's.
python3 - "$json" "$csv" <<'PY'
import csv, json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
median = {r["run_name"]: r["cpu_time"] for r in runs if r.get("aggregate_name") == "median"}
with open(sys.argv[2], "w", newline="") as f:
    out = csv.writer(f, lineterminator="\n")
    out.writerow(["problem", "request", "variant", "cpu_ns", "ratio_to_hand"])
    for name, ns in median.items():
        if name.startswith("step/"):  # a whole update: step/PROBLEM/STEPPER, no hand twin
            _, problem, variant = name.split("/")
            out.writerow([problem, "step", variant, f"{ns:.0f}", ""])
            continue
        problem, request, variant = name.split("/")
        hand = median[f"{problem}/{request}/hand"]
        out.writerow([problem, request, variant, f"{ns:.0f}", f"{ns / hand:.2f}"])
PY
echo "wrote $csv"
