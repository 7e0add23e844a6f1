#!/usr/bin/env bash
# Strong scaling of the petsc backend, 1 -> 2 MPI ranks, on grid-linear kind=laplacian
# (docs/results/distributed-scaling.md). Builds bench/petsc_scaling.cpp, runs each
# configuration once and writes docs/results/distributed-scaling.csv. Takes about six
# minutes and 2 GB of memory at the default n = 10^6; N=... SAMPLES=... change it.
#
# The noise is bench_sparse's, constant:1 (the same input as docs/results/sparse-scaling.md);
# the hypre rows are run again under a noise drawn afresh at every sample (uniform:0,2),
# whose right-hand sides no history of solves predicts.
#
# Then it draws the figure distributed-scaling.png beside the CSV (bench/distributed_scaling_figure.cpp:
# time per sample and memory per rank against the ranks). `--report-only` draws it alone from
# the CSV there is, without measuring.
set -euo pipefail
cd "$(dirname "$0")/.."
N="${N:-1000000}"
SAMPLES="${SAMPLES:-24}"
OUT="${OUT:-docs/results/distributed-scaling.csv}"
report() {
  cmake --build build -j2 --target distributed_scaling_figure
  build/bench/distributed_scaling_figure "$OUT" "$(dirname "$OUT")"
}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ "${1:-}" = --report-only ]; then
  report
  exit 0
fi
cmake --build build -j2 --target petsc_scaling
bin=build/bench/petsc_scaling
# Open MPI as root in a container: its two variables; shared memory and loopback only.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
cores=$(nproc --all)
export OMP_NUM_THREADS=1  # one thread per rank: ranks are the parallelism measured
# Ranks that wait yield their core (oversubscribed, or beside other work, spinning steals it).
export OMPI_MCA_mpi_yield_when_idle=1
{
  echo "# $(date -u +%F) $(uname -m), $cores cores, load average $(cut -d' ' -f1-3 /proc/loadavg) before, $(c++ --version | head -1), PETSc 3.18.5 (Debian), Open MPI $(mpirun --version | head -1 | awk '{print $NF}'), Release (-O3 -DNDEBUG), OMP_NUM_THREADS=1, $SAMPLES samples"
  echo "ranks,n,kind,noise,backend,status,build_s,first_sample_s,sample_s,sample_cpu_s_per_rank,iterations_per_sample,first_iterations,built_rss_mb_per_rank,peak_rss_mb_per_rank"
  for solver in hypre gamg direct; do
    for ranks in 1 2; do
      mpirun --oversubscribe -n "$ranks" "$bin" "$N" laplacian "$solver" "$SAMPLES"
    done
  done
  for ranks in 1 2; do
    mpirun --oversubscribe -n "$ranks" "$bin" "$N" laplacian hypre "$SAMPLES" noise=uniform:0,2
  done
  # The best one-process SuiteSparse backend of the sparse issue on the same input: cg with
  # the lagged CHOLMOD preconditioner (docs/sparse.md), on the one-process grid-linear.
  "$bin" "$N" laplacian cg-lagged "$SAMPLES" whole
  echo "# load average $(cut -d' ' -f1-3 /proc/loadavg) after"
} | tee "$OUT"
report
