#!/usr/bin/env bash
# Builds bench/ik_limits and runs it in full, writing docs/results/ik-limits.md and .csv (or into
# the folder given as $1): tvsolve's joint-limited formulation (limits = clamp, damp, and off for
# reference) against KDL's ChainIkSolverPos_NR_JL on every shipped model (models/*.urdf), over
# the tracking paths and 1000 seeded random reachable poses. About a minute on 2 idle cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/results}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTVSOLVE_WERROR=ON -DTVSOLVE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j "$(nproc)" --target ik_limits
mkdir -p "$out"
./build/bench/ik_limits --out "$out"
