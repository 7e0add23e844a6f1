#!/usr/bin/env bash
# The soak (not in the default suite; docs/reliability.md has its last result):
# 10^7 samples of the 10x11 system under random noise, checking that the peak
# RSS stays flat from the start to the end, that the sample times stay exact
# (t_k = t0 + k*dt, within an ulp of k*dt), and reporting the final MSSRE.
#   bash scripts/soak.sh [SAMPLES [DT [NOISE]]]     defaults: 1e7 1e-6 uniform:200,2
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTVSOLVE_WERROR=ON
cmake --build build -j "${JOBS:-$(nproc)}" --target tvsolve_soak
echo "machine: $(uname -m), $(nproc) threads, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
exec build/tests/tvsolve_soak "$@"
