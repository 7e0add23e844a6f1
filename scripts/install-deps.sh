#!/usr/bin/env bash
# Installs the Debian packages tvsolve needs. Idempotent; run as root (or with sudo).
set -euo pipefail
packages=(
  cmake g++ make ninja-build
  libeigen3-dev libsuitesparse-dev libceres-dev libnlopt-cxx-dev libomp-dev
  libbenchmark-dev catch2 libcli11-dev gnuplot-nox liborocos-kdl-dev
  graphviz  # dot, for scripts/architecture-graph.sh
  libtomlplusplus-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  # scripts/fuzz.sh (clang 15 with libFuzzer) and scripts/sanitize.sh thread (clang 14,
  # whose libomp and Archer tool let ThreadSanitizer see OpenMP)
  clang-15 libfuzzer-15-dev clang-14 libclang-rt-14-dev libomp-14-dev
  time  # /usr/bin/time -v, the peak memory of scripts/bench-sparse.sh
  # The PETSc layer (petsc backend, distributed runs under mpirun; docs/distributed.md):
  # Debian's PETSc 3.18 is built with OpenMPI, hypre, MUMPS and SuiteSparse.
  libpetsc-real-dev libopenmpi-dev openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
