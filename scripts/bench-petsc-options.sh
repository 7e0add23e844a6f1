#!/usr/bin/env bash
# PETSc option sets for the petsc backend, side by side on 2 ranks (docs/distributed.md,
# "Tuning"): each argument is one set of options (as PETSC_OPTIONS takes them; "" is the
# backend's defaults), and the sets are run in turn, REPEATS times over, so that the
# drift of a shared machine falls on all of them alike. One line per run on stdout:
#   sample_s,iterations_per_sample,peak_rss_mb_per_rank | options
#
#   bash scripts/bench-petsc-options.sh "" "-pc_hypre_boomeramg_agg_nl 1"
#   PRECONDITIONER=gamg RANKS=1 REPEATS=3 bash scripts/bench-petsc-options.sh "" "-pc_gamg_threshold 0.05"
set -euo pipefail
cd "$(dirname "$0")/.."
N="${N:-1000000}"
SAMPLES="${SAMPLES:-16}"
RANKS="${RANKS:-2}"
REPEATS="${REPEATS:-2}"
PRECONDITIONER="${PRECONDITIONER:-hypre}"
NOISE="${NOISE:-constant:1}"
[ "$#" -gt 0 ] || { echo "usage: $0 OPTIONS... (one quoted set per argument)" >&2; exit 2; }
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target petsc_scaling >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
export OMP_NUM_THREADS=1 OMPI_MCA_mpi_yield_when_idle=1
echo "# $(date -u +%FT%TZ), $RANKS ranks, n = $N, $PRECONDITIONER, noise $NOISE, $SAMPLES samples, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 0; r < REPEATS; ++r)); do
  for options in "$@"; do
    line=$(PETSC_OPTIONS="$options" mpirun --oversubscribe -n "$RANKS" build/bench/petsc_scaling \
             "$N" laplacian "$PRECONDITIONER" "$SAMPLES" "noise=$NOISE" | tail -1)
    echo "$(cut -d, -f9,11,14 <<<"$line") | $options"
  done
done
