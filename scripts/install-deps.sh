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
  valgrind  # callgrind and valgrind/callgrind.h, for scripts/count-instructions.sh
  # The PETSc layer (petsc backend, distributed runs under mpirun; docs/distributed.md):
  # Debian's PETSc 3.18 is built with OpenMPI, hypre, MUMPS and SuiteSparse.
  libpetsc-real-dev libopenmpi-dev openmpi-bin
  liburdfdom-dev  # the URDF layer (urdf-tracking, models/; docs/robots.md)
  locales  # localedef: the comma locale de_DE.UTF-8 of the locale tests (below)
)
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
# The tests run parsing and writing under a locale whose decimal separator is a comma
# (tests/test_locale.cpp, python/tests/test_locale.py) and fail where it is missing.
make_comma_locale() {
  locale -a 2>/dev/null | grep -qix 'de_DE.utf-\?8' && return 0
  echo "install-deps: making the locale de_DE.UTF-8"
  $sudo localedef -i de_DE -f UTF-8 de_DE.UTF-8
}
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  make_comma_locale
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
make_comma_locale
