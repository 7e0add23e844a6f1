#!/usr/bin/env bash
# Times every backend's factorize + solve against the explicit pseudo-inverse measured in the
# same run (bench/bench_backends) and writes docs/results/backend-cost.csv (or $1), which
# docs/backends.md's table quotes, and the machine it ran on beside it (…-machine.txt).
# Needs the benchmarks built: cmake --build build --target bench_backends.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/machine-info.sh
csv="${1:-docs/results/backend-cost.csv}"
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
./build/bench/bench_backends --benchmark_min_time=0.1 --benchmark_repetitions=9 \
    --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
    --benchmark_out="$json" --benchmark_out_format=json
machine_info > "${csv%.csv}-machine.txt"
# One row per backend and size: its median CPU time and its ratio to pinv_baseline's.
python3 - "$json" "$csv" <<'PY'
import csv, json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
median = {r["run_name"]: r["cpu_time"] for r in runs if r.get("aggregate_name") == "median"}
unit = {r["run_name"]: r["time_unit"] for r in runs if r.get("aggregate_name") == "median"}
scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
with open(sys.argv[2], "w", newline="") as f:
    out = csv.writer(f, lineterminator="\n")
    out.writerow(["backend", "size", "cpu_ns", "ratio_to_pinv"])
    for name, t in median.items():
        backend, size = name.split("/")[:2]
        ns = t * scale[unit[name]]
        base = median[f"pinv_baseline/{size}"] * scale[unit[f"pinv_baseline/{size}"]]
        out.writerow([backend, size, f"{ns:.4g}", f"{ns / base:.3f}"])
PY
echo "wrote $csv"
